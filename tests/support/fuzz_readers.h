// kao's file readers as the fuzzer sees them (tools/fuzz TARGET, tests/fuzz/reader_fuzz.cpp) and
// as the fuzz regression test replays what it found (tests/fuzz/fuzz_regression_test.cpp):
//  - each reader by name, with the folder of scenes/ its file sits in and the file's name, so a
//    fuzzed shot or face file finds the photos, expressions and head model it names by the same
//    relative paths as the files it was seeded from;
//  - a scratch copy of the repository's scenes/ (real folders, every file a symbolic link) that the
//    inputs are written into, so nothing a reader is given reaches scenes/ itself; tests/fuzz/seeds
//    is in it as scenes/fuzz/, for the seed shots that name a camera or prop file;
//  - the rule a reader is held to: bad input is refused with an InputError (exit code 2 in the
//    CLI) and nothing else.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace kao::fuzz {

struct FuzzReader {
    std::string name;    // "shot", "face", ... (tools/fuzz's TARGET)
    std::string folder;  // where in scenes/ the input is written ("" for the top)
    // The input file's name; it may depend on the bytes (".glb" or ".gltf", an image's extension).
    std::function<std::string(const uint8_t* data, size_t size)> file_name;
    std::function<void(const std::string& path)> read;  // the reader under test
};

const std::vector<FuzzReader>& fuzz_readers();
// The reader called `name`, or nullptr.
const FuzzReader* find_fuzz_reader(const std::string& name);

// The scratch copy of scenes/ (made on first use, removed when the process exits normally).
const std::string& scratch_scenes();

// What happened when a reader was given an input.
enum class ReadOutcome { Accepted, Refused, Failed };
struct ReadResult {
    ReadOutcome outcome = ReadOutcome::Accepted;
    std::string message;  // the InputError's (Refused) or the other exception's (Failed)
};

// Writes the input where `reader` reads it and runs the reader. Failed means it threw anything
// other than an InputError: a bug, which the fuzzer reports as a crash.
ReadResult read_input(const FuzzReader& reader, const uint8_t* data, size_t size);

}  // namespace kao::fuzz
