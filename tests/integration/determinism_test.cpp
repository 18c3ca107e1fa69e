// Determinism [DESIGN: Determinism]: the same shot gives bit-identical pixels whatever the thread
// count and whether a frame is rendered alone or inside a range [issue 6]: the still demo object
// under a moving camera, and the animated demo face (rebuilt for every frame).
#include "support/exr_expectations.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using kao::test::exr_pixels;

int render(const std::string& args, const std::string& shot = "shot.json") {
    const std::string demo = std::string(KAO_SOURCE_DIR) + "/scenes/demo/" + shot;
    const std::string cmd = std::string(KAO_BINARY) + " render " + demo +
                            " --resolution 192x108 --samples 4 " + args + " >/dev/null";
    return std::system(cmd.c_str());
}

TEST(Determinism, ThreadCountAndChunkingNeverChangeAFrame) {
    const fs::path dir = fs::temp_directory_path() / ("kao_det_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    ASSERT_EQ(render("--frames 20 --threads 1 --out " + (dir / "one.####.exr").string()), 0);
    ASSERT_EQ(render("--frames 19-21 --threads 2 --out " + (dir / "two.####.exr").string()), 0);
    const std::vector<float> a = exr_pixels((dir / "one.0020.exr").string()), b = exr_pixels((dir / "two.0020.exr").string());
    ASSERT_FALSE(a.empty());
    ASSERT_EQ(a.size(), b.size());
    size_t differ = 0;
    for (size_t i = 0; i < a.size(); ++i)
        differ += std::memcmp(&a[i], &b[i], sizeof(float)) != 0;
    EXPECT_EQ(differ, 0u);
    // And the frames of the range are not copies of each other: the camera moves.
    const std::vector<float> c = exr_pixels((dir / "two.0021.exr").string());
    EXPECT_NE(a, c);
    fs::remove_all(dir);
}

TEST(Determinism, AnAnimatedFaceFrameIsTheSameAloneOnTwoThreadsAndInARangeOnOne) {
    const fs::path dir = kao::test::fresh_folder("det_face");
    ASSERT_EQ(render("--frames 12-14 --threads 1 --out " + (dir / "range.####.exr").string(), "face.json"), 0);
    ASSERT_EQ(render("--frames 14 --threads 2 --out " + (dir / "alone.####.exr").string(), "face.json"), 0);
    const std::vector<float> a = exr_pixels((dir / "range.0014.exr").string());
    const std::vector<float> b = exr_pixels((dir / "alone.0014.exr").string());
    ASSERT_FALSE(a.empty());
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
    EXPECT_NE(exr_pixels((dir / "range.0013.exr").string()), a);  // the face moves: a change would show
    fs::remove_all(dir);
}

}  // namespace
