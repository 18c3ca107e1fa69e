// End to end through the kao binary: a small shot rendered to EXR and read back with
// OpenImageIO (channels, header attributes, alpha where the object is, depth of a known point);
// bad input gives exit code 2, one clear message and no output file.
#include <OpenImageIO/imageio.h>
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

kao::test::ToolRun run_kao(const std::string& args, const fs::path& dir) {
    return kao::test::run_tool(KAO_BINARY, args, dir);
}


// A 2 x 2 square at z = 0 facing +Z (one bicubic patch), a camera 4 units away on the axis.
std::string square_shot(const std::string& output, const std::string& extra = "") {
    std::ostringstream s;
    s << R"({"kao_shot": 1, "format": {"width": 64, "height": 48}, "fps": "30000/1001", "frames": [1, 3],)"
      << R"("output": ")" << output << R"(", "render": {"samples": 4},)" << extra
      << R"("surfaces": [{"degree": 3, "patches": [[)";
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            s << (i || j ? "," : "") << "[" << (-0.5 + i / 3.0) << "," << (-0.5 + j / 3.0) << ",0]";
    s << R"(]]}], "camera": {"keys": [{"frame": 1, "position": [0, 0, 4], "look_at": [0, 0, 0], "focal_mm": 50}]}})";
    return s.str();
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(RenderCli, WritesExrFramesWithChannelsHeaderAlphaAndDepth) {
    const kao::test::ScratchDir dir("render");
    write(dir / "shot.json", square_shot("frames/sq.####.exr"));
    const kao::test::ToolRun r = run_kao("render " + (dir / "shot.json").string() + " --frames 2-3", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("FRAME 2 DONE"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("FRAME 3 DONE"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "frames/sq.0001.exr"));
    const fs::path frame = dir / "frames/sq.0002.exr";
    ASSERT_TRUE(fs::exists(frame));

    auto in = OIIO::ImageInput::open(frame.string());
    ASSERT_TRUE(in) << OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    ASSERT_EQ(spec.width, 64);
    ASSERT_EQ(spec.height, 48);
    std::vector<std::string> names(spec.channelnames.begin(), spec.channelnames.end());
    EXPECT_EQ(names, (std::vector<std::string>{"R", "G", "B", "A", "Z"}));
    EXPECT_EQ(spec.channelformat(0), OIIO::TypeDesc::HALF);
    EXPECT_EQ(spec.channelformat(4), OIIO::TypeDesc::FLOAT);
    const OIIO::ParamValue* fps = spec.find_attribute("FramesPerSecond", OIIO::TypeRational);
    ASSERT_TRUE(fps);
    EXPECT_EQ(static_cast<const int*>(fps->data())[0], 30000);
    EXPECT_EQ(static_cast<const int*>(fps->data())[1], 1001);
    EXPECT_TRUE(spec.find_attribute("worldToCamera"));
    EXPECT_TRUE(spec.find_attribute("worldToNDC"));
    EXPECT_EQ(spec.get_string_attribute("compression"), "zip");
    EXPECT_EQ(std::string(spec.get_string_attribute("software")).substr(0, 4), "kao ");
    EXPECT_EQ(spec.get_string_attribute("kao/shotHash").size(), 16u);
    EXPECT_EQ(spec.get_string_attribute("kao/frame"), "2");

    std::vector<float> px(size_t(64) * 48 * 5);
    ASSERT_TRUE(in->read_image(0, 0, 0, 5, OIIO::TypeDesc::FLOAT, px.data()));
    auto at = [&](int x, int y, int c) { return px[(size_t(y) * 64 + x) * 5 + c]; };
    // The square covers the middle: 50 mm on 36 mm at distance 4 shows 2.88 units across 64 px,
    // so the unit square spans about 22 px around the centre.
    EXPECT_FLOAT_EQ(at(32, 24, 3), 1.0f);
    EXPECT_FLOAT_EQ(at(2, 2, 3), 0.0f);
    EXPECT_FLOAT_EQ(at(32, 24, 4), 4.0f);  // depth of the square's centre: exactly the distance
    EXPECT_TRUE(std::isinf(at(2, 2, 4)));
    EXPECT_GT(at(32, 24, 0), 0.0f);  // lit
    // An edge pixel is partly covered: anti-aliased alpha strictly between 0 and 1.
    int partial = 0;
    for (int x = 0; x < 64; ++x) partial += at(x, 24, 3) > 0.02f && at(x, 24, 3) < 0.98f;
    EXPECT_GE(partial, 2);
}

TEST(RenderCli, BadShotIsExitTwoWithFileAndPointerAndNoOutput) {
    const kao::test::ScratchDir dir("bad");
    std::string text = square_shot("out.####.exr");
    text.replace(text.find("\"focal_mm\": 50"), 14, "\"focal_mm\": \"50mm\"");
    write(dir / "shot.json", text);
    const kao::test::ToolRun r = run_kao("render " + (dir / "shot.json").string(), dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("shot.json"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("/camera/keys/0/focal_mm"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.0001.exr"));
}

TEST(RenderCli, BadFrameRangeAndPatternAreExitTwo) {
    const kao::test::ScratchDir dir("range");
    write(dir / "shot.json", square_shot("out.####.exr"));
    kao::test::ToolRun r = run_kao("render " + (dir / "shot.json").string() + " --frames 5-1", dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--frames"), std::string::npos) << r.err;
    r = run_kao("render " + (dir / "shot.json").string() + " --out " + (dir / "single.exr").string(), dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("frame pattern"), std::string::npos) << r.err;
    r = run_kao("check " + (dir / "shot.json").string(), dir);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.0001.exr"));  // check renders nothing
}

TEST(RenderCli, UnwritableOutputFailsTheFrameWithExitOne) {
    const kao::test::ScratchDir dir("unwritable");
    write(dir / "blocker", "a file where a folder should be");
    write(dir / "shot.json", square_shot("blocker/out.####.exr"));
    const kao::test::ToolRun r = run_kao("render " + (dir / "shot.json").string() + " --frames 1", dir);
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.out.find("FRAME 1 FAILED"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("blocker"), std::string::npos) << r.out;
}

TEST(RenderCli, VersionAndHelp) {
    const kao::test::ScratchDir dir("version");
    kao::test::ToolRun r = run_kao("--version", dir);
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("kao "), std::string::npos);
    r = run_kao("--help", dir);
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("render"), std::string::npos);
}

}  // namespace
