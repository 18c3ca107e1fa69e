// A glTF prop in a shot renders with the prop shader: the glTF quad, lit head-on by a distant
// light (no noise), covers its pixels (alpha 1, partId prop), its left half shows the red texel
// and its right half the green one at Lambert's brightness; a shadow_catcher override
// turns a glTF ground into the plate's matte under a shot surface's shadow; the CLI renders the
// shot to an EXR with the same colours and stops with exit code 2 at a bad prop.
#include "io/color_config.h"
#include "batch/shot_binding.h"
#include "io/shot_file.h"
#include "support/exr_expectations.h"
#include "support/gltf_scene.h"
#include "support/run_tool.h"
#include "support/shot_json.h"
#include <gtest/gtest.h>
#include <cmath>
#include <fstream>

namespace kao {
namespace {

using nlohmann::json;

constexpr int kWidth = 64, kHeight = 48;
constexpr double kIntensity = 2.0;
const std::array<uint8_t, 3> kRed{200, 30, 30}, kGreen{20, 180, 40};

// The camera 3 units in front of the origin, looking at it; a distant light from the camera's side.
json quad_shot(const json& props) {
    return {{"kao_shot", 1},
            {"format", {{"width", kWidth}, {"height", kHeight}}},
            {"fps", 25},
            {"frames", {1, 1}},
            {"render", {{"samples", 4}, {"aovs", {"partId", "shadow"}}}},
            {"props", props},
            {"camera", {{"keys", {{{"frame", 1}, {"position", {0, 0, 3}}, {"look_at", {0, 0, 0}}, {"focal_mm", 50}}}}}},
            {"light", {{"direction", {0, 0, 1}}, {"intensity", kIntensity}}},
            {"sky", {{"intensity", 0.0}}}};
}

// The quad, 1.5 units wide, its texture's left column red and right column green (nearest).
std::string write_textured_quad(const std::string& name) {
    test::QuadScene q;
    q.png = test::two_column_png(kRed, kGreen);
    q.child_scale = 1.5;
    q.mag_filter = 9728;
    const std::string file = name + ".glb";
    test::quad_gltf(q).write_glb((test::shot_test_folder() / file).string());
    return file;
}

Vec3f linear(const std::array<uint8_t, 3>& srgb) {
    std::vector<float> rgb = {srgb[0] / 255.0f, srgb[1] / 255.0f, srgb[2] / 255.0f};
    ColorConfig::default_config().to_working(rgb, "sRGB - Texture", "");
    return Vec3f(rgb[0], rgb[1], rgb[2]);
}

Film render(const Shot& shot) {
    DecodedPhotos photos;
    return bind_shot(shot, photos).renderer()->render(1).film;
}

// The film pixel that sees world point `p` at frame 1.
size_t pixel_seeing(const Shot& shot, const Film& film, const Vec3d& p) {
    Vec2d r;
    EXPECT_TRUE(FilmCamera(shot.camera.at(1), shot.format).project(p, r));
    return film.index(int(std::floor(r.x)), int(std::floor(r.y)));
}

void expect_rgb(const float* px, const Vec3f& expected, float tolerance, const char* what) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(px[c], expected[c], tolerance * std::max(expected[c], 0.01f)) << what << " channel " << c;
}

TEST(GltfPropRender, TheBaseColourTextureShowsOnTheLitProp) {
    // Without the dielectric lobe (f0 0.04 by the metallic-roughness mapping) the prop is Lambert:
    // head-on under the distant light, the texel's colour times E / pi exactly.
    const json prop = {{"gltf", write_textured_quad("prop_render")}, {"material", {{"specular", 0.0}}}};
    const Shot shot = load_shot(test::write_shot("prop_render", quad_shot(json::array({prop}))));
    const Film film = render(shot);
    const float lambert = float(kIntensity / kPi);
    const Vec3f red = linear(kRed) * lambert, green = linear(kGreen) * lambert;
    for (const double y : {-0.4, 0.0, 0.4}) {
        const size_t left = pixel_seeing(shot, film, Vec3d(-0.375, y, 0)), right = pixel_seeing(shot, film, Vec3d(0.375, y, 0));
        EXPECT_EQ(film.rgba[4 * left + 3], 1.0f);
        EXPECT_EQ(film.rgba[4 * right + 3], 1.0f);
        EXPECT_EQ(film.part[left], float(FramePart::Prop));
        EXPECT_EQ(film.part[right], float(FramePart::Prop));
        expect_rgb(&film.rgba[4 * left], red, 1e-3f, "left half: the red texel");
        expect_rgb(&film.rgba[4 * right], green, 1e-3f, "right half: the green texel");
    }
    const size_t outside = pixel_seeing(shot, film, Vec3d(1.0, 0.0, 0));
    EXPECT_EQ(film.rgba[4 * outside + 3], 0.0f);
    EXPECT_EQ(film.part[outside], float(FramePart::None));
}

TEST(GltfPropRender, AShadowCatcherOverrideOnAGltfGround) {
    // The quad laid flat (turned -90 degrees about x: facing +y) 4 units wide at y = -0.5, a
    // shot surface 0.6 wide above it at y = 0, lit from up and to the left: the shadow falls to
    // the right of the surface, where the camera sees the ground.
    const std::string ground = write_textured_quad("catcher_ground");
    json shot = quad_shot(json::array({{{"gltf", ground},
                                        {"transform", {{"scale", 4.0 / 1.5}, {"rotate_deg", {-90, 0, 0}}, {"translate", {0, -0.5, 0}}}},
                                        {"material", {{"shadow_catcher", true}}}}}));
    json patch = json::array();
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) patch.push_back({-0.3 + 0.2 * i, 0.0, -0.3 + 0.2 * j});
    shot["surfaces"] = json::array({{{"degree", 3}, {"patches", {patch}}, {"albedo", {0.8, 0.8, 0.8}}}});
    shot["light"]["direction"] = {-1, 1, 0};
    shot["camera"]["keys"][0]["position"] = {0, 1.5, 4};
    shot["camera"]["keys"][0]["look_at"] = {0.3, -0.5, 0};
    const Shot s = load_shot(test::write_shot("catcher", shot));
    const Film film = render(s);
    const size_t shadowed = pixel_seeing(s, film, Vec3d(0.5, -0.5, 0.0)), lit = pixel_seeing(s, film, Vec3d(-1.0, -0.5, 0.8));
    EXPECT_NEAR(film.rgba[4 * shadowed + 3], 1.0f, 1e-3f) << "the shadow, fully in the matte";
    EXPECT_NEAR(film.shadow[shadowed], 1.0f, 1e-3f);
    EXPECT_EQ(film.rgba[4 * lit + 3], 0.0f) << "lit ground: the plate shows through";
    for (const size_t i : {shadowed, lit}) {
        EXPECT_EQ(film.rgba[4 * i], 0.0f) << "never seen in RGB";
        EXPECT_EQ(film.part[i], float(FramePart::Prop));
    }
    const size_t surface = pixel_seeing(s, film, Vec3d(0.0, 0.0, 0.0));
    EXPECT_EQ(film.rgba[4 * surface + 3], 1.0f) << "the shot surface still renders beside the glTF prop";
    EXPECT_GT(film.rgba[4 * surface], 0.1f);
}

TEST(GltfPropRender, TheCliWritesThePropAndRefusesABadOne) {
    const test::ScratchDir dir("gltf_prop_cli");
    const std::string glb = write_textured_quad("cli_quad");
    json shot = quad_shot(json::array({{{"gltf", (test::shot_test_folder() / glb).string()}}}));
    shot["output"] = "frame.#.exr";
    std::ofstream(dir / "shot.json") << shot.dump();
    const test::ToolRun r = test::run_tool(KAO_BINARY, "render " + (dir / "shot.json").string(), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    auto in = OIIO::ImageInput::open((dir / "frame.1.exr").string());
    ASSERT_TRUE(in);
    const OIIO::ImageSpec spec = in->spec();
    const int part = spec.channelindex("partId");
    ASSERT_GE(part, 0);
    const std::vector<float> px = test::exr_pixels((dir / "frame.1.exr").string());
    const Shot s = load_shot((dir / "shot.json").string());
    Film layout = make_film(s.format, 0, {});
    const size_t left = pixel_seeing(s, layout, Vec3d(-0.375, 0.2, 0)), right = pixel_seeing(s, layout, Vec3d(0.375, 0.2, 0));
    const size_t n = size_t(spec.nchannels);
    EXPECT_EQ(px[left * n + size_t(part)], float(FramePart::Prop));
    EXPECT_GT(px[left * n], 10 * px[left * n + 1]) << "red on the left";
    EXPECT_GT(px[right * n + 1], 10 * px[right * n]) << "green on the right";

    shot["props"][0]["gltf"] = "missing.glb";
    std::ofstream(dir / "bad.json") << shot.dump();
    const test::ToolRun bad = test::run_tool(KAO_BINARY, "check " + (dir / "bad.json").string(), dir);
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("/props/0/gltf"), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find("missing.glb"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace kao
