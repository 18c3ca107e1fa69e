// RayScene: Embree hits map back to the right mesh triangle and barycentrics (quads and
// repeated-corner triangles alike), and the quad pairing halves the primitives.
#include "render/ray_scene.h"
#include "scene/camera_path.h"
#include "support/patches.h"
#include "tessellate/dice.h"
#include <gtest/gtest.h>
#include <random>

namespace kao {
namespace {

TEST(RayScene, HitsMapBackToTheirTriangles) {
    DicingCamera cam;
    cam.world_to_camera = look_at_matrix(Vec3d(0.3, 1.5, 3.0), Vec3d(0, 0, 0), 0).inverse();
    cam.focal_px = 400;
    cam.width = 320;
    cam.height = 240;
    const PatchNetwork net(test::ring_patches(8, 6));
    DicingRate rate;
    rate.pixels = 4;
    TriangleMesh mesh = dice(net, cam, rate);
    const size_t triangles = mesh.triangle_count();
    RayDevice device;
    const RayScene scene(device, std::move(mesh), std::vector<uint32_t>(net.size(), 0));
    EXPECT_LT(scene.primitive_count(), triangles * 3 / 4);

    std::mt19937 rng(3);
    std::uniform_real_distribution<float> d(-1.0f, 1.0f);
    int hits = 0, second_halves = 0;
    for (int k = 0; k < 4000; ++k) {
        const Vec3f o(0.3f, 1.5f, 3.0f);
        const Vec3f target(d(rng) * 1.3f, d(rng) * 0.4f, d(rng) * 1.3f);
        const Vec3f dir = (target - o).normalized();
        const RayHit hit = scene.intersect(Ray{o, dir});
        // A shadow ray along the same line to just before the hit, and one past it.
        EXPECT_EQ(scene.occluded(Ray{o, dir, hit.found() ? hit.t * 1.01f : INFINITY}), hit.found()) << "ray " << k;
        if (!hit.found()) continue;
        EXPECT_FALSE(scene.occluded(Ray{o, dir, hit.t * 0.99f})) << "ray " << k;
        ++hits;
        ASSERT_EQ(hit.geometry, RayScene::kMeshGeometry);
        const uint32_t t = hit.element;
        const float b1 = hit.b1, b2 = hit.b2;
        const TriangleMesh& m = scene.mesh();
        second_halves += t > 0 && !m.quad_start[t] && m.quad_start[t - 1];  // a pair's (a0, a2, d)
        const Vec3f p = m.positions[m.indices[3 * t]] * (1 - b1 - b2) + m.positions[m.indices[3 * t + 1]] * b1 +
                        m.positions[m.indices[3 * t + 2]] * b2;
        ASSERT_LT((p - (o + dir * hit.t)).length(), 1e-4f) << "ray " << k;
        ASSERT_LT((p - hit.point()).length(), 1e-4f) << "ray " << k;
        ASSERT_GE(b1, -1e-5f);
        ASSERT_GE(b2, -1e-5f);
        ASSERT_LE(b1 + b2, 1.0f + 1e-5f);
        // The shading point is on the hit's patch, at the (u, w) the corners interpolate to.
        const ShadingPoint sp = scene.shading_point(hit);
        ASSERT_EQ(sp.patch, m.triangle_patch[t]);
        ASSERT_LT((to_float(net.patch(sp.patch).evaluate(sp.uw.x, sp.uw.y)) - p).length(), 0.02f) << "ray " << k;
        ASSERT_LE(sp.ng.dot(dir), 0.0f);  // turned toward the viewer
    }
    EXPECT_GT(hits, 1000);
    EXPECT_GT(second_halves, 100);  // both halves of the quads were exercised
}

}  // namespace
}  // namespace kao

namespace kao {
namespace {

TEST(RayScene, SpheresAreHitWithTheirOwnCoordinates) {
    RayDevice device;
    TriangleMesh empty;
    const RayScene scene(device, empty, {}, {RaySphere{Vec3f(0, 0, -5), 1.0f, Vec3f(0, 0, 1), 7}});
    const RayHit hit = scene.intersect(Ray{Vec3f(0, 0, 0), Vec3f(0, 0, -1)});
    ASSERT_EQ(hit.geometry, RayScene::kSphereGeometry);
    EXPECT_NEAR(hit.t, 4.0f, 1e-5f);
    EXPECT_EQ(scene.spheres()[hit.element].slot, 7u);
    // Straight at the front of the gaze axis: angle 0 from it, the normal back along the ray.
    const ShadingPoint sp = scene.shading_point(hit);
    EXPECT_EQ(sp.surface, 7u);
    EXPECT_EQ(sp.patch, UINT32_MAX);
    EXPECT_NEAR(sp.uw.x, 0.0f, 1e-3f);
    EXPECT_NEAR((sp.n - Vec3f(0, 0, 1)).length(), 0.0f, 1e-5f);
    EXPECT_NEAR((sp.p - Vec3f(0, 0, -4)).length(), 0.0f, 1e-5f);
    // From the side (+x) the angle is a right angle.
    const RayHit side = scene.intersect(Ray{Vec3f(5, 0, -5), Vec3f(-1, 0, 0)});
    ASSERT_TRUE(side.found());
    EXPECT_NEAR(scene.shading_point(side).uw.x, float(M_PI / 2), 1e-3f);
    // A miss: nothing found, t stays the ray's tfar; a short ray stops before the sphere.
    const RayHit miss = scene.intersect(Ray{Vec3f(0, 0, 0), Vec3f(0, 0, 1), 100.0f});
    EXPECT_FALSE(miss.found());
    EXPECT_EQ(miss.t, 100.0f);
    EXPECT_FALSE(scene.intersect(Ray{Vec3f(0, 0, 0), Vec3f(0, 0, -1), 3.5f}).found());
    EXPECT_TRUE(scene.occluded(Ray{Vec3f(0, 0, 0), Vec3f(0, 0, -1), 4.5f}));
    EXPECT_FALSE(scene.occluded(Ray{Vec3f(0, 0, 0), Vec3f(0, 0, -1), 3.5f}));
}

TEST(OcclusionMesh, BlocksOnlyTheRaysThatCrossItsTriangles) {
    RayDevice device;
    // One square (two triangles) in z = -1, x and y in [-1, 1].
    const std::vector<Vec3f> positions = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}};
    const OcclusionMesh square(device, positions, {0, 1, 2, 0, 2, 3});
    EXPECT_TRUE(square.occluded(Ray{Vec3f(0.5f, 0.2f, 0), Vec3f(0, 0, -1)}));
    EXPECT_TRUE(square.occluded(Ray{Vec3f(-0.5f, 0.7f, 0), Vec3f(0, 0, -1)}));
    EXPECT_FALSE(square.occluded(Ray{Vec3f(1.5f, 0, 0), Vec3f(0, 0, -1)}));       // beside it
    EXPECT_FALSE(square.occluded(Ray{Vec3f(0, 0, 0), Vec3f(0, 0, 1)}));           // away from it
    EXPECT_FALSE(square.occluded(Ray{Vec3f(0, 0, 0), Vec3f(0, 0, -1), 0.5f}));    // short of it
}

}  // namespace
}  // namespace kao
