// Distance heat: against a flat reference (the plane z = 0), a point in front of it along its
// normal is "outside" (red side of the scale), one behind it "inside" (blue side), one beyond the
// search distance magenta; the colour is the scale's at distance / face width, times the shade.
#include "shaders/distance_heat.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>

namespace kao {
namespace {

TriangleMesh plane_mesh() {
    TriangleMesh m;
    m.positions = {Vec3f(-10, -10, 0), Vec3f(10, -10, 0), Vec3f(10, 10, 0), Vec3f(-10, 10, 0)};
    m.normals.assign(4, Vec3f(0, 0, 1));
    m.indices = {0, 1, 2, 0, 2, 3};
    m.vertex_patch.assign(4, 0);
    m.vertex_uw.assign(4, Vec2f(0.0f));
    m.triangle_patch.assign(2, 0);
    m.quad_start.assign(2, 0);
    m.corner_uw.assign(6, Vec2f(0.0f));
    return m;
}

ShadingPoint at_height(float z) {
    ShadingPoint sp;
    sp.p = Vec3f(0.5f, 0.25f, z);
    sp.n = sp.ng = Vec3f(0, 0, 1);
    return sp;
}

void expect_colour(const Vec3f& got, const Vec3f& want) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-5f) << c;
}

TEST(DistanceHeat, ColoursTheSignedDistanceAsAFractionOfTheFaceWidth) {
    const RayDevice device;
    const RayScene plane(device, plane_mesh(), {0});
    const float width = 2.0f;
    const DistanceHeatShader heat(plane, width);
    const Vec3f toward_camera(0, 0, 1);  // shade 1
    expect_colour(heat.emission(at_height(0.06f), toward_camera), heat_colour(0.03f));    // outside by 0.03 W
    expect_colour(heat.emission(at_height(-0.06f), toward_camera), heat_colour(-0.03f));  // inside by 0.03 W
    expect_colour(heat.emission(at_height(0.6f), toward_camera), heat_colour(0.0f, false));  // beyond 0.25 W
    // Viewed at 60 degrees the colour is shaded by 0.65 + 0.35 cos.
    const Vec3f oblique(0.0f, std::sqrt(0.75f), 0.5f);
    expect_colour(heat.emission(at_height(0.06f), oblique), heat_colour(0.03f) * (0.65f + 0.35f * 0.5f));
}

TEST(DistanceHeat, TheScaleRunsFromBlueThroughWhiteToRed) {
    const Vec3f inside = heat_colour(-kHeatFullScale), on = heat_colour(0.0f), outside = heat_colour(kHeatFullScale);
    EXPECT_GT(inside.z, inside.x + 0.5f);
    EXPECT_GT(outside.x, outside.z + 0.5f);
    EXPECT_GT(std::min({on.x, on.y, on.z}), 0.85f);
    // Saturated beyond the full scale; half way is between.
    expect_colour(heat_colour(3 * kHeatFullScale), outside);
    expect_colour(heat_colour(-3 * kHeatFullScale), inside);
    const Vec3f half = heat_colour(0.5f * kHeatFullScale);
    EXPECT_GT(half.x, half.z + 0.5f);
    EXPECT_GT(half.y, outside.y);
    expect_colour(heat_colour(0.0f, false), Vec3f(1, 0, 1));
}

}  // namespace
}  // namespace kao
