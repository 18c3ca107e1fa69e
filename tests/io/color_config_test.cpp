// Colour management [issue 5]: kao's OCIO config passes ociocheck; an sRGB photo value of 0.5 is
// 0.214 in scene-linear and comes back as 0.5 through the sRGB display's Standard view; the
// Filmic view rolls highlights off below white; an unknown colour space names the file and lists
// the config's spaces.
#include "base/error.h"
#include "io/color_config.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

const std::string kConfig = std::string(KAO_SOURCE_DIR) + "/scenes/ocio/config.ocio";

TEST(ColorConfig, OcioCheckPassesWithoutWarnings) {
    const test::ScratchDir dir("kao_ociocheck");
    const test::ToolRun r = test::run_tool("ociocheck", "--iconfig " + kConfig, dir);
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("passed"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("WARNING"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("ERROR"), std::string::npos) << r.out;
}

TEST(ColorConfig, SrgbHalfIsPoint214LinearAndBack) {
    const ColorConfig c(kConfig);
    std::vector<float> rgb = {0.5f, 0.5f, 0.5f, 0.0f, 1.0f, 0.04045f};
    c.to_working(rgb, "sRGB", "photo.png");
    EXPECT_NEAR(rgb[0], 0.21404, 1e-4);
    EXPECT_NEAR(rgb[3], 0.0, 1e-7);
    EXPECT_NEAR(rgb[4], 1.0, 1e-5);
    EXPECT_NEAR(rgb[5], 0.04045 / 12.92, 1e-5);  // the curve's linear toe
    c.to_display(rgb, "sRGB", "Standard", "preview");
    EXPECT_NEAR(rgb[0], 0.5, 1e-4);
    EXPECT_NEAR(rgb[5], 0.04045, 1e-4);
    // Data and linear pass through.
    std::vector<float> data = {0.25f, 2.0f, -1.0f};
    c.to_working(data, "raw", "n.exr");
    EXPECT_EQ(data, (std::vector<float>{0.25f, 2.0f, -1.0f}));
}

TEST(ColorConfig, FilmicRollsHighlightsOffAndKeepsGreyNearStandard) {
    const ColorConfig c(kConfig);
    std::vector<float> film = {0.18f, 0.18f, 0.18f, 4.0f, 4.0f, 4.0f, 16.0f, 16.0f, 16.0f};
    std::vector<float> plain = film;
    c.to_display(film, "Rec.1886 Rec.709", "Filmic", "preview");
    c.to_display(plain, "Rec.1886 Rec.709", "Standard", "preview");
    EXPECT_NEAR(film[0], plain[0], 0.06);  // mid grey where it was
    EXPECT_LT(film[3], 1.0f);              // 4x over white still below the top
    EXPECT_LT(film[3], film[6]);           // and brighter still is brighter
    EXPECT_GE(plain[3], 1.0f);             // the un-tone-mapped view clips
}

TEST(ColorConfig, UnknownColourSpaceNamesTheFileAndTheChoices) {
    const ColorConfig c(kConfig);
    std::vector<float> rgb = {0.5f, 0.5f, 0.5f};
    try {
        c.to_working(rgb, "Adobe RGB", "front.png");
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("front.png"), std::string::npos) << m;
        EXPECT_NE(m.find("\"Adobe RGB\""), std::string::npos) << m;
        EXPECT_NE(m.find("\"sRGB - Texture\""), std::string::npos) << m;
    }
    EXPECT_THROW(ColorConfig("/nonexistent/config.ocio"), InputError);
}

}  // namespace
}  // namespace kao
