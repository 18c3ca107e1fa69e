// A .chan camera end to end through the kao binary: `kao check` accepts the shot, `kao render`
// sees the square where the file's camera looks at it and not once the file pans away; a bad
// line is exit code 2 with the file and the line in the message.
#include "support/exr_expectations.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

kao::test::ToolRun run_kao(const std::string& args, const fs::path& dir) { return kao::test::run_tool(KAO_BINARY, args, dir); }

// A unit square at z = 0 facing +Z, frames 1-3, the camera from cam.chan.
std::string chan_shot() {
    std::ostringstream s;
    s << R"({"kao_shot": 1, "format": {"width": 64, "height": 48}, "fps": 25, "frames": [1, 3],)"
      << R"("output": "out.####.exr", "render": {"samples": 1}, "surfaces": [{"degree": 3, "patches": [[)";
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) s << (i || j ? "," : "") << "[" << (-0.5 + i / 3.0) << "," << (-0.5 + j / 3.0) << ",0]";
    s << R"(]]}], "camera": {"chan": "cam.chan"}})";
    return s.str();
}

// Alpha at the frame's centre pixel.
float centre_alpha(const fs::path& exr) {
    const std::vector<float> px = kao::test::exr_pixels(exr.string());
    const size_t channels = 5;  // R G B A Z
    if (px.size() != 64 * 48 * channels) return -1;
    return px[(24 * 64 + 32) * channels + 3];
}

TEST(MatchmoveCli, ChanCameraChecksAndRenders) {
    const kao::test::ScratchDir dir("chan_camera");
    std::ofstream(dir / "shot.json") << chan_shot();
    // 4 units in front of the square, 30° vertical field of view; frame 3 pans 90° to look down -X.
    std::ofstream(dir / "cam.chan") << "1 0 0 4 0 0 0 30\n2 0 0 4 0 0 0 30\n3 0 0 4 0 90 0 30\n";
    kao::test::ToolRun r = run_kao("check " + (dir / "shot.json").string(), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    r = run_kao("render " + (dir / "shot.json").string() + " --frames 1,3", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_FLOAT_EQ(centre_alpha(dir / "out.0001.exr"), 1.0f);
    EXPECT_FLOAT_EQ(centre_alpha(dir / "out.0003.exr"), 0.0f);
}

TEST(MatchmoveCli, ABadChanLineIsExitTwo) {
    const kao::test::ScratchDir dir("chan_camera_bad");
    std::ofstream(dir / "shot.json") << chan_shot();
    std::ofstream(dir / "cam.chan") << "1 0 0 4 0 0 0 30\n2 0 0 4 0 0 30\n3 0 0 4 0 0 0 30\n";
    const kao::test::ToolRun r = run_kao("check " + (dir / "shot.json").string(), dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("cam.chan: line 2: 7 columns: expected 8"), std::string::npos) << r.err;
}

}  // namespace
