// kao render --preview: a PNG beside each EXR, the frame over black through the chosen display
// and view; its pixels are the EXR's beauty through OCIO, quantised; bad choices are exit code 2.
#include "io/color_config.h"
#include "support/run_tool.h"
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

std::vector<float> read_pixels(const std::string& path, int& w, int& h, int channels) {
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in) << path;
    if (!in) return {};
    w = in->spec().width;
    h = in->spec().height;
    std::vector<float> px(size_t(w) * size_t(h) * size_t(channels));
    in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, px.data());
    return px;
}

TEST(Preview, PngBesideTheExrIsTheBeautyThroughTheView) {
    const test::ScratchDir dir("kao_preview");
    const std::string shot = std::string(KAO_SOURCE_DIR) + "/scenes/demo/face.json";
    const test::ToolRun r = test::run_tool(KAO_BINARY, "render " + shot + " --frames 45 --samples 2 --resolution 160x90 --preview png --out " +
                                                           (dir / "f.####.exr").string(), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    int w = 0, h = 0, pw = 0, ph = 0;
    std::vector<float> exr = read_pixels((dir / "f.0045.exr").string(), w, h, 3);
    const std::vector<float> png = read_pixels((dir / "f.0045.png").string(), pw, ph, 3);
    ASSERT_EQ(w, pw);
    ASSERT_EQ(h, ph);
    ColorConfig(std::string(KAO_SOURCE_DIR) + "/scenes/ocio/config.ocio").to_display(exr, "sRGB", "Standard", "test");
    double worst = 0, lit = 0;
    for (size_t i = 0; i < exr.size(); ++i) {
        worst = std::max(worst, std::abs(double(std::clamp(exr[i], 0.0f, 1.0f)) - png[i]));
        lit += png[i] > 0.2;
    }
    EXPECT_LE(worst, 1.0 / 255 + 2e-3);  // quantisation, and the EXR's half floats
    EXPECT_GT(lit, 100);                 // the face is there
    // Unknown choices are found before rendering.
    EXPECT_EQ(test::run_tool(KAO_BINARY, "render " + shot + " --frames 45 --preview tiff --out " + (dir / "g.####.exr").string(), dir).code, 2);
    const test::ToolRun v = test::run_tool(KAO_BINARY, "check " + shot + " --preview png --view Cinema", dir);
    EXPECT_EQ(v.code, 2);
    EXPECT_NE(v.err.find("no view \"Cinema\""), std::string::npos) << v.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "g.0045.exr"));
}

}  // namespace
}  // namespace kao
