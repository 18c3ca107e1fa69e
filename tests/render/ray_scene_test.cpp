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
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        RTCRayHit rh{};
        rh.ray.org_x = o.x; rh.ray.org_y = o.y; rh.ray.org_z = o.z;
        rh.ray.dir_x = dir.x; rh.ray.dir_y = dir.y; rh.ray.dir_z = dir.z;
        rh.ray.tfar = INFINITY;
        rh.ray.mask = ~0u;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene.get(), &ctx, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
        ++hits;
        float b1, b2;
        const uint32_t t = scene.triangle_of_hit(rh.hit.primID, rh.hit.u, rh.hit.v, b1, b2);
        second_halves += rh.hit.u + rh.hit.v > 1.0f;
        const TriangleMesh& m = scene.mesh();
        const Vec3f p = m.positions[m.indices[3 * t]] * (1 - b1 - b2) + m.positions[m.indices[3 * t + 1]] * b1 +
                        m.positions[m.indices[3 * t + 2]] * b2;
        ASSERT_LT((p - (o + dir * rh.ray.tfar)).length(), 1e-4f) << "ray " << k;
        ASSERT_GE(b1, -1e-5f);
        ASSERT_GE(b2, -1e-5f);
        ASSERT_LE(b1 + b2, 1.0f + 1e-5f);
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
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh{};
    rh.ray.dir_z = -1;
    rh.ray.tfar = INFINITY;
    rh.ray.mask = ~0u;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene.get(), &ctx, &rh);
    ASSERT_EQ(rh.hit.geomID, RayScene::kSphereGeometry);
    EXPECT_NEAR(rh.ray.tfar, 4.0f, 1e-5f);
    EXPECT_EQ(scene.spheres()[rh.hit.primID].slot, 7u);
}

}  // namespace
}  // namespace kao
