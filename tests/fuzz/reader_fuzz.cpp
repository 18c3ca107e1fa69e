// The libFuzzer entry point for every reader of tests/support/fuzz_readers.h: $KAO_FUZZ_TARGET
// names the reader (tools/fuzz TARGET sets it). A reader that throws anything but an InputError
// aborts, so libFuzzer keeps the input as a crash; ASan and UBSan (KAO_FUZZ builds with both)
// report the rest.
#include "support/fuzz_readers.h"
#include <cstdio>
#include <cstdlib>

namespace {
const kao::fuzz::FuzzReader* reader = nullptr;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    const char* name = std::getenv("KAO_FUZZ_TARGET");
    reader = name ? kao::fuzz::find_fuzz_reader(name) : nullptr;
    if (!reader) {
        std::fprintf(stderr, "kao_fuzz: set KAO_FUZZ_TARGET to one of:");
        for (const kao::fuzz::FuzzReader& r : kao::fuzz::fuzz_readers()) std::fprintf(stderr, " %s", r.name.c_str());
        std::fprintf(stderr, "\n");
        std::exit(2);
    }
    kao::fuzz::scratch_scenes();  // made before the first input, not timed with it
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const kao::fuzz::ReadResult r = kao::fuzz::read_input(*reader, data, size);
    if (r.outcome == kao::fuzz::ReadOutcome::Failed) {
        std::fprintf(stderr, "kao_fuzz %s: the reader threw something other than an InputError: %s\n",
                     reader->name.c_str(), r.message.c_str());
        std::abort();
    }
    return 0;
}
