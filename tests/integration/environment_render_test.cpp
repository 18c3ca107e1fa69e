// A rendered frame's background is the environment along each camera ray, as the emitter's own
// lookup gives it (unturned, the studio's fill is ahead; turned 90°, wall), with alpha 1 when the
// environment is visible and 0 when not.
#include "batch/shot_binding.h"
#include "io/shot_file.h"
#include "render/environment_emitter.h"
#include "support/shot_json.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

using nlohmann::json;

const std::string kStudio = std::string(KAO_SOURCE_DIR) + "/scenes/environments/studio.exr";

// The studio's fill light, as tools/src/make_environment.cpp places it.
const Vec3f kFill = Vec3f(0.75f, 0.12f, 0.65f).normalized();

// A camera looking at the fill; the shot's flat patch is behind it: every pixel is background.
json background_shot(double rotation_deg, bool visible) {
    json shot = test::minimal_shot();
    shot["format"] = {{"width", 64}, {"height", 36}};
    shot["render"] = {{"samples", 4}};
    shot["camera"]["keys"][0]["position"] = {0, 0, 5};
    shot["camera"]["keys"][0]["look_at"] = {kFill.x, kFill.y, 5 + kFill.z};
    shot["lights"] = json::array({{{"type", "environment"}, {"image", kStudio}, {"rotation_deg", rotation_deg},
                                   {"visible", visible}}});
    return shot;
}

Film render_background(const std::string& name, double rotation_deg, bool visible, Vec3f& expected_centre) {
    const Shot shot = load_shot(test::write_shot(name, background_shot(rotation_deg, visible)));
    DecodedPhotos photos;
    const ShotBinding bound = bind_shot(shot, photos);
    expected_centre = bound.lights.owned.at(0)->escaped(kFill);
    return bound.renderer()->render(1).film;
}

TEST(EnvironmentRender, BackgroundIsTheImageAlongTheCameraRay) {
    for (const double rotation : {0.0, 90.0}) {
        Vec3f expected;
        const Film film = render_background("env_background", rotation, true, expected);
        // Between the four centre pixels: the ray toward kFill (the fill's flat middle, or wall).
        Vec3f centre(0.0f);
        float alpha = 0;
        for (int y = 17; y <= 18; ++y)
            for (int x = 31; x <= 32; ++x) {
                const float* px = &film.rgba[4 * film.index(x, y)];
                centre += Vec3f(px[0], px[1], px[2]) / 4.0f;
                alpha += px[3] / 4.0f;
            }
        EXPECT_NEAR(alpha, 1.0f, 1e-6f);
        EXPECT_NEAR(centre.x, expected.x, 0.02f * expected.x) << "rotation " << rotation;
        EXPECT_NEAR(centre.z, expected.z, 0.02f * expected.z) << "rotation " << rotation;
    }
    // The two rotations see different parts of the studio, so the check above tells them apart.
    Vec3f unturned, turned;
    render_background("env_unturned", 0, true, unturned);
    render_background("env_turned", 90, true, turned);
    EXPECT_GT(unturned.z, 10 * turned.z);  // the fill's radiance is 3.4 in blue, the wall's 0.07
}

TEST(EnvironmentRender, HiddenEnvironmentLeavesAlphaZero) {
    Vec3f expected;
    const Film film = render_background("env_hidden", 0, false, expected);
    EXPECT_EQ(film.rgba[4 * film.index(32, 18) + 3], 0.0f);
    EXPECT_EQ(film.rgba[4 * film.index(32, 18)], 0.0f);
}

}  // namespace
}  // namespace kao
