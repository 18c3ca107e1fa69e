// The readers as tools/fuzz drives them (tests/support/fuzz_readers.h), in the ordinary test run:
// the hand-made seeds are what their readers accept, garbage and cut-short files are refused with
// an InputError naming the file, and every input a fuzzing run found (tests/fuzz/regressions/
// TARGET/) is refused or read cleanly now that it is fixed.
#include "support/fuzz_readers.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>

namespace fs = std::filesystem;
using namespace kao::fuzz;

namespace {

std::vector<uint8_t> file_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const fs::path kFuzzDir = fs::path(KAO_SOURCE_DIR) / "tests" / "fuzz";

// A valid file of each reader's kind: the seeds the fuzzer starts from.
const std::map<std::string, std::vector<fs::path>>& valid_seeds() {
    static const std::map<std::string, std::vector<fs::path>> seeds = {
        {"shot", {kFuzzDir / "seeds/shot/keys.json", kFuzzDir / "seeds/shot/gltf_camera_props_lights.json",
                  kFuzzDir / "seeds/shot/chan_camera.json", fs::path(KAO_SOURCE_DIR) / "scenes/demo/face.json"}},
        {"face", {fs::path(KAO_SOURCE_DIR) / "scenes/faces/lee/face.json",
                  fs::path(KAO_SOURCE_DIR) / "scenes/faces/test-heads/broad/face.json"}},
        {"chan", {kFuzzDir / "seeds/chan/dolly.chan", kFuzzDir / "seeds/chan/no-vfov.chan"}},
        {"gltf_prop", {kFuzzDir / "seeds/gltf/prop.gltf", kFuzzDir / "seeds/gltf/prop.glb"}},
        {"gltf_camera", {kFuzzDir / "seeds/gltf/camera.gltf", kFuzzDir / "seeds/gltf/camera.glb"}},
        {"take_csv", {kFuzzDir / "seeds/take_csv/take.csv"}},
        {"take_gltf", {kFuzzDir / "seeds/gltf/take.gltf", kFuzzDir / "seeds/gltf/take.glb"}},
        {"image", {kFuzzDir / "seeds/image/small.png", kFuzzDir / "seeds/image/small.jpg",
                   fs::path(KAO_SOURCE_DIR) / "scenes/environments/studio.exr"}},
        {"exr_check", {fs::path(KAO_SOURCE_DIR) / "tests/golden/face_frame.exr", kFuzzDir / "seeds/exr/small.exr"}},
        {"expression", {fs::path(KAO_SOURCE_DIR) / "scenes/expressions/smile.json",
                        fs::path(KAO_SOURCE_DIR) / "scenes/expressions/arkit/jawOpen.json",
                        kFuzzDir / "seeds/expression/controls.json"}},
    };
    return seeds;
}

std::string outcome_text(const ReadResult& r) {
    return std::string(r.outcome == ReadOutcome::Accepted ? "accepted" : r.outcome == ReadOutcome::Refused ? "refused" : "FAILED") +
           (r.message.empty() ? "" : ": " + r.message);
}

}  // namespace

TEST(FuzzReaders, EveryReaderHasValidSeedsThatItAccepts) {
    for (const FuzzReader& reader : fuzz_readers()) {
        ASSERT_TRUE(valid_seeds().count(reader.name)) << reader.name << " has no seeds";
        for (const fs::path& seed : valid_seeds().at(reader.name)) {
            const std::vector<uint8_t> bytes = file_bytes(seed);
            ASSERT_FALSE(bytes.empty()) << seed;
            const ReadResult r = read_input(reader, bytes.data(), bytes.size());
            // The resume check refuses nothing: a frame of another size is "not complete", read cleanly.
            EXPECT_EQ(r.outcome, ReadOutcome::Accepted) << reader.name << " " << seed << ": " << outcome_text(r);
        }
    }
}

TEST(FuzzReaders, GarbageAndCutShortFilesAreRefusedWithAnInputErrorNamingTheFile) {
    std::mt19937 random(16);
    for (const FuzzReader& reader : fuzz_readers()) {
        if (reader.name == "exr_check") continue;  // answers "not a complete frame", below
        std::vector<std::vector<uint8_t>> inputs;
        std::vector<uint8_t> garbage(512);
        for (uint8_t& b : garbage) b = uint8_t(random());
        inputs.push_back(garbage);
        inputs.emplace_back();  // an empty file
        const std::vector<uint8_t> seed = file_bytes(valid_seeds().at(reader.name).front());
        inputs.emplace_back(seed.begin(), seed.begin() + std::ptrdiff_t(seed.size() / 2));  // cut short
        for (const std::vector<uint8_t>& input : inputs) {
            const ReadResult r = read_input(reader, input.data(), input.size());
            EXPECT_EQ(r.outcome, ReadOutcome::Refused) << reader.name << ": " << outcome_text(r);
            EXPECT_NE(r.message.find("fuzz-"), std::string::npos) << reader.name << ": " << r.message;
        }
    }
}

TEST(FuzzReaders, TheResumeCheckCallsADamagedFrameIncomplete) {
    const std::vector<uint8_t> frame = file_bytes(valid_seeds().at("exr_check").front());
    std::vector<uint8_t> cut(frame.begin(), frame.begin() + std::ptrdiff_t(frame.size() / 2));
    EXPECT_EQ(read_input(*find_fuzz_reader("exr_check"), cut.data(), cut.size()).outcome, ReadOutcome::Accepted);
}

TEST(FuzzRegressions, EveryInputAFuzzerFoundIsNowReadOrRefusedCleanly) {
    size_t replayed = 0;
    for (const FuzzReader& reader : fuzz_readers()) {
        const fs::path dir = kFuzzDir / "regressions" / reader.name;
        if (!fs::is_directory(dir)) continue;
        for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
            const std::vector<uint8_t> bytes = file_bytes(e.path());
            const ReadResult r = read_input(reader, bytes.data(), bytes.size());
            EXPECT_NE(r.outcome, ReadOutcome::Failed) << e.path() << ": " << outcome_text(r);
            ++replayed;
        }
    }
    if (replayed == 0) GTEST_SKIP() << "no fuzzer findings committed in tests/fuzz/regressions";
}

TEST(FuzzReaders, TheScratchScenesLeaveTheRepositoryUntouched) {
    const std::vector<uint8_t> text = {'{', '}'};
    read_input(*find_fuzz_reader("shot"), text.data(), text.size());
    EXPECT_FALSE(fs::exists(fs::path(KAO_SOURCE_DIR) / "scenes/demo/fuzz-shot.json"));
    EXPECT_TRUE(fs::is_directory(fs::path(scratch_scenes()) / "demo"));
    EXPECT_TRUE(fs::is_symlink(fs::path(scratch_scenes()) / "demo/face.json"));
}
