// The shot file's lights: a "lights" array of every type reads back and binds to emitters (an
// environment replacing the sky, its image converted from its colour space); the older "light"
// and "sky" keys keep working; mistakes name the JSON pointer.
#include "batch/shot_binding.h"
#include "io/shot_file.h"
#include "render/environment_emitter.h"
#include "support/shot_json.h"
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace kao {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::load_error;
using test::minimal_shot;
using test::write_shot;

// A 4 x 2 float EXR in the shot folder's "env/" subfolder: texel (x, y) has R = G = B =
// 0.1 (x + 4 y + 1). Its path relative to the shot files.
std::string write_environment_image() {
    const fs::path dir = test::shot_test_folder() / "env";
    fs::create_directories(dir);
    const fs::path path = dir / "grey.exr";
    std::vector<float> pixels;
    for (int i = 0; i < 8; ++i)
        for (int c = 0; c < 3; ++c) pixels.push_back(0.1f * float(i + 1));
    auto out = OIIO::ImageOutput::create(path.string());
    EXPECT_TRUE(out && out->open(path.string(), OIIO::ImageSpec(4, 2, 3, OIIO::TypeDesc::FLOAT)));
    EXPECT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
    out->close();
    return "env/grey.exr";
}

// The shot's lights as its binding makes them (the emitters do not refer to the shot).
BoundLights lights_of(const Shot& shot) {
    DecodedPhotos photos;
    return bind_shot(shot, photos).lights;
}

json every_light() {
    return json::array({
        {{"type", "distant"}, {"direction", {0, 3, 0}}, {"color", {1, 0.5, 0.25}}, {"intensity", 2}, {"angle_deg", 0.5},
         {"samples", 2}},
        {{"type", "sphere"}, {"position", {1, 2, 3}}, {"radius", 0.25}, {"color", {1, 1, 0.5}}, {"intensity", 40}, {"samples", 4}},
        {{"type", "rect"}, {"center", {0, 2, 1}}, {"edge_u", {1, 0, 0}}, {"edge_v", {0, 0, 0.5}}, {"intensity", 8}},
        {{"type", "environment"}, {"image", write_environment_image()}, {"intensity", 2}, {"rotation_deg", 90},
         {"visible", true}, {"samples", 8}},
    });
}

TEST(LightFile, LightsArrayReadsBack) {
    json shot = minimal_shot();
    shot["lights"] = every_light();
    const Shot s = load_shot(write_shot("every_light", shot));
    const ShotLights& l = s.lights;
    ASSERT_EQ(l.distant.size(), 1u);  // the array's only: no default key light beside it
    EXPECT_EQ(l.distant[0].direction, Vec3d(0, 1, 0));
    EXPECT_EQ(l.distant[0].color, Vec3d(1, 0.5, 0.25));
    EXPECT_EQ(l.distant[0].intensity, 2);
    EXPECT_EQ(l.distant[0].angle_deg, 0.5);
    EXPECT_EQ(l.distant[0].samples, 2);
    ASSERT_EQ(l.spheres.size(), 1u);
    EXPECT_EQ(l.spheres[0].position, Vec3d(1, 2, 3));
    EXPECT_EQ(l.spheres[0].radius, 0.25);
    EXPECT_EQ(l.spheres[0].color, Vec3d(1, 1, 0.5));
    EXPECT_EQ(l.spheres[0].intensity, 40);
    EXPECT_EQ(l.spheres[0].samples, 4);
    ASSERT_EQ(l.rects.size(), 1u);
    EXPECT_EQ(l.rects[0].center, Vec3d(0, 2, 1));
    EXPECT_EQ(l.rects[0].edge_u, Vec3d(1, 0, 0));
    EXPECT_EQ(l.rects[0].edge_v, Vec3d(0, 0, 0.5));
    EXPECT_EQ(l.rects[0].intensity, 8);
    ASSERT_TRUE(l.environment.has_value());
    EXPECT_EQ(fs::path(l.environment->image), (test::shot_test_folder() / "env" / "grey.exr").lexically_normal());
    EXPECT_EQ(l.environment->color_space, "");
    EXPECT_EQ(l.environment->intensity, 2);
    EXPECT_EQ(l.environment->rotation_deg, 90);
    EXPECT_TRUE(l.environment->visible);
    EXPECT_EQ(l.environment->samples, 8);
}

TEST(LightFile, EnvironmentReplacesTheSkyWhenBound) {
    json shot = minimal_shot();
    shot["lights"] = every_light();
    const BoundLights bound = lights_of(load_shot(write_shot("bound", shot)));
    ASSERT_EQ(bound.owned.size(), 4u);  // distant, sphere, rect, environment: no sky
    EXPECT_EQ(bound.owned[3]->samples, 8);
    EXPECT_TRUE(bound.owned[3]->visible_in_background());
    const auto* env = dynamic_cast<const EnvironmentEmitter*>(bound.owned[3].get());
    ASSERT_NE(env, nullptr);
    // Rotated 90°, the image centre faces -Z: the even blend of texels 1, 2 of both rows (2, 3,
    // 6 and 7 tenths), times the intensity 2.
    EXPECT_NEAR(env->escaped(Vec3f(0, 0, -1)).x, 2 * 0.1f * (2 + 3 + 6 + 7) / 4.0f, 1e-5f);
    EXPECT_EQ(env->samples, 8);
}

TEST(LightFile, EnvironmentImageIsConvertedFromItsColourSpace) {
    json shot = minimal_shot();
    shot["lights"] = json::array({{{"type", "environment"}, {"image", write_environment_image()}, {"color_space", "sRGB"}}});
    const BoundLights bound = lights_of(load_shot(write_shot("srgb_environment", shot)));
    ASSERT_EQ(bound.owned.size(), 1u);
    // At -Z (s = 1/4, t = 1/2) the lookup blends texels 0, 1 of both rows evenly, after their
    // conversion from sRGB to linear.
    const auto decode = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
    const double expected = (decode(0.1) + decode(0.2) + decode(0.5) + decode(0.6)) / 4;
    const Vec3f value = bound.owned[0]->escaped(Vec3f(0, 0, -1));
    EXPECT_NEAR(value.y, expected, 1e-4);
    EXPECT_GT(std::abs(expected - 0.35), 0.1);  // not the undecoded blend
}

TEST(LightFile, WithoutLightsTheOlderKeysGiveTheLights) {
    const Shot plain = load_shot(write_shot("no_lights", minimal_shot()));
    ASSERT_EQ(plain.lights.distant.size(), 1u);  // the default key light
    EXPECT_EQ(plain.lights.distant[0].direction, DistantLight{}.direction);
    EXPECT_FALSE(plain.lights.environment.has_value());
    const BoundLights bound = lights_of(plain);
    EXPECT_EQ(bound.owned.size(), 2u);  // the key light and the default sky

    json shot = minimal_shot();
    shot["lights"] = json::array({{{"type", "sphere"}, {"position", {0, 1, 0}}}});
    shot["sky"] = {{"intensity", 0.2}, {"visible", true}};
    const Shot s = load_shot(write_shot("sphere_and_sky", shot));
    EXPECT_TRUE(s.lights.distant.empty());
    EXPECT_EQ(s.lights.sky.intensity, 0.2);
    EXPECT_EQ(lights_of(s).owned.size(), 2u);  // the sphere and the sky
}

// --- mistakes --------------------------------------------------------------------------------

json shot_with_lights(const json& lights) {
    json shot = minimal_shot();
    shot["lights"] = lights;
    return shot;
}

TEST(LightFileErrors, UnknownTypeListsTheChoices) {
    EXPECT_EQ(load_error("spot", shot_with_lights(json::array({{{"type", "distant"}}, {{"type", "spot"}}})), "/lights/1/type"),
              "unknown light type \"spot\"; the types are \"distant\", \"sphere\", \"rect\", \"environment\"");
    EXPECT_EQ(load_error("sphre", shot_with_lights(json::array({{{"type", "sphre"}}})), "/lights/0/type"),
              "unknown light type \"sphre\" (did you mean \"sphere\"?); the types are \"distant\", \"sphere\", \"rect\", "
              "\"environment\"");
}

TEST(LightFileErrors, MissingTypeOrNotAnObject) {
    EXPECT_EQ(load_error("no_type", shot_with_lights(json::array({{{"position", {0, 0, 0}}}})), "/lights/0"),
              "missing required key \"type\" (expected the light's type: \"distant\", \"sphere\", \"rect\", \"environment\")");
    EXPECT_EQ(load_error("not_object", shot_with_lights(json::array({3})), "/lights/0"),
              "expected a light object {type, ...} with type \"distant\", \"sphere\", \"rect\", \"environment\", got 3");
    EXPECT_EQ(load_error("not_array", shot_with_lights({{"type", "sphere"}}), "/lights").substr(0, 40),
              "expected an array of lights {type, ...},");
}

TEST(LightFileErrors, MissingImageFile) {
    const json lights = json::array({{{"type", "environment"}, {"image", "env/nowhere.exr"}}});
    EXPECT_EQ(load_error("missing_image", shot_with_lights(lights), "/lights/0/image"),
              "no such image file: " + (test::shot_test_folder() / "env" / "nowhere.exr").lexically_normal().string());
}

TEST(LightFileErrors, UnreadableImageFile) {
    fs::create_directories(test::shot_test_folder() / "env");
    std::ofstream(test::shot_test_folder() / "env" / "notes.exr") << "not an image";
    const json lights = json::array({{{"type", "environment"}, {"image", "env/notes.exr"}}});
    const std::string message = load_error("unreadable_image", shot_with_lights(lights), "/lights/0/image");
    EXPECT_EQ(message.rfind("cannot read the image " + (test::shot_test_folder() / "env" / "notes.exr").string(), 0), 0u)
        << message;
}

TEST(LightFileErrors, LightWithLights) {
    json shot = shot_with_lights(json::array({{{"type", "sphere"}, {"position", {0, 1, 0}}}}));
    shot["light"] = {{"intensity", 1}};
    EXPECT_EQ(load_error("light_and_lights", shot, "/light"),
              "expected either \"light\" or \"lights\", not both (give the distant light in \"lights\" as "
              "{\"type\": \"distant\", ...})");
}

TEST(LightFileErrors, SkyWithEnvironment) {
    json shot = shot_with_lights(json::array({{{"type", "environment"}, {"image", write_environment_image()}}}));
    shot["sky"] = {{"intensity", 1}};
    EXPECT_EQ(load_error("sky_and_environment", shot, "/sky"),
              "expected no \"sky\" with an environment light (/lights/0 replaces the uniform sky)");
}

TEST(LightFileErrors, TwoEnvironments) {
    const json env = {{"type", "environment"}, {"image", write_environment_image()}};
    EXPECT_EQ(load_error("two_environments", shot_with_lights(json::array({env, env})), "/lights/1"),
              "expected at most one environment light (/lights/0 is one already)");
}

TEST(LightFileErrors, FieldsAreCheckedPerType) {
    EXPECT_EQ(load_error("radius_key", shot_with_lights(json::array({{{"type", "sphere"}, {"position", {0, 0, 0}}, {"radius_m", 1}}})),
                         "/lights/0/radius_m")
                  .substr(0, 37),
              "unknown key \"radius_m\" (did you mean ");
    EXPECT_EQ(load_error("no_position", shot_with_lights(json::array({{{"type", "sphere"}}})), "/lights/0"),
              "missing required key \"position\" (expected the sphere's centre [x, y, z])");
    EXPECT_EQ(load_error("bad_radius", shot_with_lights(json::array({{{"type", "sphere"}, {"position", {0, 0, 0}}, {"radius", 0}}})),
                         "/lights/0/radius"),
              "expected a positive number, got 0");
    const json parallel = {{"type", "rect"}, {"center", {0, 0, 0}}, {"edge_u", {1, 0, 0}}, {"edge_v", {-2, 0, 0}}};
    EXPECT_EQ(load_error("parallel_edges", shot_with_lights(json::array({parallel})), "/lights/0/edge_v"),
              "expected an edge vector not parallel to edge_u (the light emits along edge_u x edge_v), got [-2,0,0]");
    const json space = {{"type", "environment"}, {"image", write_environment_image()}, {"color_space", "Kodachrome"}};
    EXPECT_EQ(load_error("bad_space", shot_with_lights(json::array({space})), "/lights/0/color_space").substr(0, 32),
              "no colour space \"Kodachrome\" in ");
    EXPECT_EQ(load_error("environment_position", shot_with_lights(json::array({{{"type", "environment"}, {"position", {0, 0, 0}}}})),
                         "/lights/0/position")
                  .substr(0, 24),
              "unknown key \"position\" (");
}

}  // namespace
}  // namespace kao
