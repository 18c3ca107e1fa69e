// End to end through the kao binary: a small shot rendered to EXR and read back with
// OpenImageIO (channels, header attributes, alpha where the object is, depth of a known point);
// bad input gives exit code 2, one clear message and no output file.
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenImageIO/imageio.h>
#include "support/exr_expectations.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

kao::test::ToolRun run_kao(const std::string& args, const fs::path& dir) {
    return kao::test::run_tool(KAO_BINARY, args, dir);
}


// A unit square at z = 0 facing +Z (one bicubic patch), a camera 4 units away on the axis.
std::string square_shot(const std::string& output, const std::string& extra = "",
                        const std::string& render = R"({"samples": 4})") {
    std::ostringstream s;
    s << R"({"kao_shot": 1, "format": {"width": 64, "height": 48}, "fps": "30000/1001", "frames": [1, 3],)"
      << R"("output": ")" << output << R"(", "render": )" << render << "," << extra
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
    // Where and how it was made: the shot by its absolute path, the host, the pixels' colour
    // space, the lens (the shot's 50 mm on the default 36 x 24 mm filmback), samples and seconds.
    const std::string shot_file = spec.get_string_attribute("kao/shotFile");
    EXPECT_TRUE(fs::path(shot_file).is_absolute()) << shot_file;
    EXPECT_EQ(fs::path(shot_file), fs::absolute(dir / "shot.json").lexically_normal());
    EXPECT_FALSE(std::string(spec.get_string_attribute("kao/host")).empty());
    EXPECT_EQ(spec.get_string_attribute("kao/colorSpace"), "Linear Rec.709");
    EXPECT_FLOAT_EQ(spec.get_float_attribute("kao/focalLengthMm"), 50.0f);
    EXPECT_FLOAT_EQ(spec.get_float_attribute("kao/filmbackWidthMm"), 36.0f);
    EXPECT_FLOAT_EQ(spec.get_float_attribute("kao/filmbackHeightMm"), 24.0f);
    EXPECT_FLOAT_EQ(spec.get_float_attribute("kao/samples"), 4.0f);
    EXPECT_GT(spec.get_float_attribute("kao/renderSeconds"), 0.0f);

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

// The shot's "aovs" and "overscan_percent" reach the file: the chosen channels only (no Z: the
// list replaces the default), the data window grown by 10% a side (6.4 -> 6 and 4.8 -> 5 px) over
// the 64x48 display window, pixel-centre data on the square; the preview shows the display window.
TEST(RenderCli, AovsAndOverscanFromTheShotReachTheExr) {
    const kao::test::ScratchDir dir("render_aovs");
    write(dir / "shot.json",
          square_shot("frames/sq.####.exr", "",
                      R"({"samples": 2, "aovs": ["N", "P", "motion", "albedo", "partId", "shadow"], "overscan_percent": 10})"));
    const kao::test::ToolRun r = run_kao("render " + (dir / "shot.json").string() + " --frames 2 --preview png", dir);
    ASSERT_EQ(r.code, 0) << r.err << r.out;
    const fs::path frame = dir / "frames/sq.0002.exr";
    auto in = OIIO::ImageInput::open(frame.string());
    ASSERT_TRUE(in) << OIIO::geterror();
    const OIIO::ImageSpec spec = in->spec();
    kao::test::expect_windows(spec, {-6, -5, 76, 58}, {0, 0, 64, 48});
    std::vector<std::string> names(spec.channelnames.begin(), spec.channelnames.end());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"A", "B", "G", "N.X", "N.Y", "N.Z", "P.X", "P.Y", "P.Z", "R", "albedo.B",
                                               "albedo.G", "albedo.R", "motion.X", "motion.Y", "partId", "shadow"}));
    EXPECT_FLOAT_EQ(spec.get_float_attribute("kao/overscanPercent", -1), 10.0f);
    EXPECT_FALSE(spec.get_string_attribute("kao/partIds").empty());

    const int n = spec.nchannels;
    std::vector<float> px(size_t(spec.width) * size_t(spec.height) * size_t(n));
    ASSERT_TRUE(in->read_image(0, 0, 0, n, OIIO::TypeDesc::FLOAT, px.data()));
    auto at = [&](int display_x, int display_y, const std::string& channel) {
        const int c = spec.channelindex(channel);
        EXPECT_GE(c, 0) << channel;
        return px[(size_t(display_y - spec.y) * size_t(spec.width) + size_t(display_x - spec.x)) * size_t(n) + size_t(c)];
    };
    EXPECT_EQ(at(32, 24, "partId"), 5.0f);  // a prop (a shot surface)
    EXPECT_EQ(at(-6, -5, "partId"), 0.0f);  // the overscan's corner: nothing
    EXPECT_NEAR(at(32, 24, "N.Z"), 1.0f, 1e-5);
    EXPECT_NEAR(at(32, 24, "P.Z"), 0.0f, 1e-5);
    EXPECT_NEAR(at(32, 24, "P.X"), 0.0f, 0.05);  // the pixel centre is a little off the axis
    EXPECT_GT(at(32, 24, "albedo.R"), 0.0f);

    auto png = OIIO::ImageInput::open((dir / "frames/sq.0002.png").string());
    ASSERT_TRUE(png) << OIIO::geterror();
    EXPECT_EQ(png->spec().width, 64);
    EXPECT_EQ(png->spec().height, 48);
    EXPECT_EQ(png->spec().x, 0);
}

// A 29.97 drop-frame shot starting at 00:00:00;00: the frame 17982 frames later is written with
// timeCode 00:10:00;00 (drop-frame) in its EXR header.
TEST(RenderCli, DropFrameTimecodeTenMinutesOnInTheHeader) {
    const kao::test::ScratchDir dir("render_timecode");
    std::string text = square_shot("tc.####.exr", R"("timecode": "00:00:00;00",)", R"({"samples": 1})");
    text.replace(text.find("\"frames\": [1, 3]"), 16, "\"frames\": [1, 17983]");
    write(dir / "shot.json", text);
    const kao::test::ToolRun r =
        run_kao("render " + (dir / "shot.json").string() + " --frames 17983 --resolution 16x12", dir);
    ASSERT_EQ(r.code, 0) << r.err << r.out;
    Imf::InputFile file((dir / "tc.17983.exr").string().c_str());
    kao::test::expect_timecode(file.header(), 0, 10, 0, 0, true);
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
    // Frames the shot (1-3) does not have: refused by check and render alike, nothing written.
    for (const char* command : {"check", "render"}) {
        r = run_kao(std::string(command) + " " + (dir / "shot.json").string() + " --frames 2-5", dir);
        EXPECT_EQ(r.code, 2) << command;
        EXPECT_NE(r.err.find("--frames: 2 frames (4 to 5) outside the shot's frames 1-3"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("shot.json: /frames"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(fs::exists(dir / "out.0002.exr"));
}

// Issue 16: the command line's overrides have the shot file's limits (io/shot_limits.h).
TEST(RenderCli, OverridesThatWouldExhaustTheMachineAreExitTwoNamingTheOption) {
    const kao::test::ScratchDir dir("limits");
    write(dir / "shot.json", square_shot("out.####.exr"));
    const std::string shot = (dir / "shot.json").string();
    kao::test::ToolRun r = run_kao("render " + shot + " --frames 1 --resolution 20000x20", dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("kao: --resolution: expected WIDTHxHEIGHT like 1920x1080, each side 1..16384"), std::string::npos)
        << r.err;
    r = run_kao("render " + shot + " --frames 1 --resolution 16000x9000", dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("kao: --resolution: expected a frame of at most 35389440 pixels"), std::string::npos) << r.err;
    r = run_kao("render " + shot + " --frames 1 --dicing-rate 0.001", dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--dicing-rate"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.0001.exr"));
}

// The command line is read before the shot's faces are made (a head fit each): with a face file
// that is not there, a mistaken override is what the message names.
TEST(RenderCli, AMistakenOverrideIsNamedBeforeTheFacesAreMade) {
    const kao::test::ScratchDir dir("override_first");
    write(dir / "shot.json", square_shot("out.####.exr", R"("faces": [{"id": "a", "face": "missing/face.json"}],)"));
    const std::string shot = (dir / "shot.json").string();
    kao::test::ToolRun r = run_kao("render " + shot + " --frames 1", dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("missing/face.json"), std::string::npos) << r.err;  // the face is read without them
    r = run_kao("render " + shot + " --frames 1 --compression zipp", dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--compression"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("missing/face.json"), std::string::npos) << r.err;
    r = run_kao("render " + shot + " --frames 1 --resolution 0x0", dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--resolution"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.0001.exr"));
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
