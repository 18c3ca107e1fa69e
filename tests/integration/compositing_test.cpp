// Compositing over a live plate: a kao frame laid over a plate with OpenImageIO's `over` (what
// `oiiotool fg.exr plate.exr --over` does) shows no dark or light fringe at the silhouette. The
// square is lit head-on by a distant light alone (a delta light: no noise), so its colour O is the
// same everywhere; with correct premultiplication every composite pixel is A O + (1 - A) P, on
// the line between object and plate, whatever its coverage A.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

// A unit square (one bicubic patch) turned 27 degrees in the image plane, so its edges cross
// pixels at every coverage.
std::string slanted_square_shot(const std::string& output) {
    std::ostringstream s;
    s << R"({"kao_shot": 1, "format": {"width": 96, "height": 64}, "fps": 24, "frames": [1, 1],)"
      << R"("output": ")" << output << R"(", "render": {"samples": 16},)"
      << R"("light": {"direction": [0, 0, 1], "intensity": 2.0}, "sky": {"intensity": 0.0},)"
      << R"("surfaces": [{"degree": 3, "albedo": [0.8, 0.6, 0.4], "transform": {"rotate_deg": [0, 0, 27]}, "patches": [[)";
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            s << (i || j ? "," : "") << "[" << (-0.5 + i / 3.0) << "," << (-0.5 + j / 3.0) << ",0]";
    s << R"(]]}], "camera": {"keys": [{"frame": 1, "position": [0, 0, 3], "look_at": [0, 0, 0], "focal_mm": 50}]}})";
    return s.str();
}

TEST(Compositing, OverAPlateHasNoFringeAtTheSilhouette) {
    const kao::test::ScratchDir dir("compositing");
    std::ofstream(dir / "shot.json") << slanted_square_shot("fg.#.exr");
    const kao::test::ToolRun r = kao::test::run_tool(KAO_BINARY, "render " + (dir / "shot.json").string(), dir);
    ASSERT_EQ(r.code, 0) << r.err;

    OIIO::ImageBuf fg((dir / "fg.1.exr").string());
    ASSERT_TRUE(fg.read(0, 0, 0, 4, true, OIIO::TypeDesc::FLOAT)) << fg.geterror();
    const int w = fg.spec().width, h = fg.spec().height;
    // The object's colour, from the fully covered middle.
    float o[4];
    fg.getpixel(w / 2, h / 2, o, 4);
    ASSERT_FLOAT_EQ(o[3], 1.0f);
    ASSERT_GT(o[0], 0.1f);

    // A plate brighter than the object in one channel and darker in another.
    const float plate_rgba[4] = {0.15f, 0.9f, 0.5f, 1.0f};
    OIIO::ImageBuf plate(OIIO::ImageSpec(w, h, 4, OIIO::TypeDesc::FLOAT));
    OIIO::ImageBufAlgo::fill(plate, plate_rgba);
    OIIO::ImageBuf fg_rgba = OIIO::ImageBufAlgo::channels(fg, 4, {0, 1, 2, 3});
    const OIIO::ImageBuf comp = OIIO::ImageBufAlgo::over(fg_rgba, plate);
    ASSERT_FALSE(comp.has_error()) << comp.geterror();

    int edge = 0;
    float worst = 0.0f, outside = 0.0f;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            float f[4], c[4];
            fg_rgba.getpixel(x, y, f, 4);
            comp.getpixel(x, y, c, 4);
            const float a = f[3];
            edge += a > 0.05f && a < 0.95f;
            for (int k = 0; k < 3; ++k) {
                const float expected = a * o[k] + (1.0f - a) * plate_rgba[k];
                worst = std::max(worst, std::abs(c[k] - expected));
                const float lo = std::min(o[k], plate_rgba[k]), hi = std::max(o[k], plate_rgba[k]);
                outside = std::max({outside, lo - c[k], c[k] - hi});
            }
        }
    }
    EXPECT_GE(edge, 60) << "the slanted square's edges cross pixels at partial coverage";
    // Half-float beauty: about 1e-3 relative.
    EXPECT_LT(worst, 2e-3f) << "a composite pixel is off the object-plate line: a fringe";
    EXPECT_LT(outside, 1e-3f) << "a composite pixel is darker or lighter than both object and plate";
}

}  // namespace
