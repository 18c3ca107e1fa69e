// Colour management [issue 5]: kao's OCIO config passes ociocheck; an sRGB photo value of 0.5 is
// 0.214 in scene-linear and comes back as 0.5 through the sRGB display's Standard view; the
// Filmic view rolls highlights off below white; an unknown colour space names the file and lists
// the config's spaces.
#include "base/error.h"
#include "io/color_config.h"
#include "io/shot_file.h"
#include <nlohmann/json.hpp>
#include <fstream>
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

TEST(ColorConfig, AnotherWorkingSpace) {
    const ColorConfig c(kConfig, "ACES2065-1");
    EXPECT_EQ(c.working_space(), "ACES2065-1");
    std::vector<float> red = {1.0f, 0.0f, 0.0f};
    c.to_working(red, "linear", "plate.exr");  // Rec.709 red in AP0
    EXPECT_NEAR(red[0], 0.4397, 1e-3);
    EXPECT_NEAR(red[1], 0.0898, 1e-3);
    EXPECT_NEAR(red[2], 0.0175, 1e-3);
    EXPECT_EQ(ColorConfig(kConfig).working_space(), "Linear Rec.709");  // the scene_linear role
    EXPECT_THROW(ColorConfig(kConfig, "Nope"), InputError);
}

// A shot naming its colour settings: checked when the shot loads.
TEST(ColorConfig, AShotNamesItsConfigAndWorkingSpace) {
    const test::ScratchDir dir("kao_shot_color");
    nlohmann::json shot;
    std::ifstream(std::string(KAO_SOURCE_DIR) + "/scenes/demo/shot.json") >> shot;
    shot["color"] = {{"config", kConfig}, {"working_space", "ACES2065-1"}};
    std::ofstream(dir / "a.json") << shot.dump();
    const Shot s = load_shot((dir / "a.json").string());
    EXPECT_EQ(s.color.working_space, "ACES2065-1");
    EXPECT_EQ(color_config_of(s)->working_space(), "ACES2065-1");
    // One config per shot: its readers, its binding and its previews share the one built.
    EXPECT_EQ(color_config_of(s).get(), color_config_of(s).get());
    EXPECT_EQ(color_config_of(s).get(), ColorConfig::shared(kConfig, "ACES2065-1").get());
    EXPECT_EQ(color_config_of(Shot{}).get(), &ColorConfig::default_config());
    shot["color"] = {{"working_space", "Adobe RGB"}};
    std::ofstream(dir / "b.json") << shot.dump();
    try {
        load_shot((dir / "b.json").string());
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/color/working_space"), std::string::npos) << e.what();
    }
    shot["color"] = {{"config", "missing.ocio"}};
    std::ofstream(dir / "c.json") << shot.dump();
    EXPECT_THROW(load_shot((dir / "c.json").string()), InputError);
}

// The shot's timecode: its first frame's; a frame 17982 later at 29.97 drop-frame is ten minutes on.
TEST(ShotTimecode, TheFirstFrameCarriesTheStart) {
    const test::ScratchDir dir("kao_shot_timecode");
    nlohmann::json shot;
    std::ifstream(std::string(KAO_SOURCE_DIR) + "/scenes/demo/shot.json") >> shot;
    shot["fps"] = {30000, 1001};
    shot["frames"] = {1001, 20000};
    shot["timecode"] = "00:00:00;00";
    std::ofstream(dir / "a.json") << shot.dump();
    const Shot s = load_shot((dir / "a.json").string());
    EXPECT_EQ(timecode_of(s, 1001)->text(), "00:00:00;00");
    EXPECT_EQ(timecode_of(s, 1001 + 17982)->text(), "00:10:00;00");
    shot["fps"] = 25;
    std::ofstream(dir / "b.json") << shot.dump();
    try {
        load_shot((dir / "b.json").string());
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/timecode"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace kao
