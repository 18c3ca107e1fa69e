// RayScene: Embree hits map back to the right mesh triangle and barycentrics (quads and
// repeated-corner triangles alike), and the quad pairing halves the primitives.
#include "render/ray_scene.h"
#include "scene/camera_path.h"
#include "support/patches.h"
#include "tessellate/dice.h"
#include <gtest/gtest.h>
#include <cfloat>
#include <cmath>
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

// A grid of camera rays over a diced torus with an eyeball in front of it, row by row: coherent
// rays, as the integrator traces them.
struct CameraGrid {
    TriangleMesh mesh;
    std::vector<RaySphere> spheres{RaySphere{Vec3f(0.0f, 0.6f, 0.0f), 0.25f, Vec3f(0, 0, 1), 3}};
    std::vector<Ray> rays;
    size_t patches = 0;
    CameraGrid(int width, int height) {
        DicingCamera cam;
        const Vec3d eye(0.3, 1.5, 3.0);
        cam.world_to_camera = look_at_matrix(eye, Vec3d(0, 0, 0), 0).inverse();
        cam.focal_px = 0.8 * width;
        cam.width = width;
        cam.height = height;
        const PatchNetwork net(test::ring_patches(8, 6));
        patches = net.size();
        DicingRate rate;
        rate.pixels = 2;
        mesh = dice(net, cam, rate);
        const Mat4d to_world = cam.world_to_camera.inverse();
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const Vec3d d_cam((x + 0.5 - 0.5 * width) / cam.focal_px, -(y + 0.5 - 0.5 * height) / cam.focal_px, -1.0);
                Vec3d d;
                to_world.multDirMatrix(d_cam, d);
                rays.push_back(Ray{to_float(eye), to_float(d.normalized()), INFINITY, 0.0f});
            }
    }
};

// Packets find the same first hit as single rays: the same geometry, element and barycentrics to
// the bit; the distance t and the unnormalised normal may differ in their last bits (Embree's
// 8-wide kernel computes them otherwise than its single-ray one: on this grid about 1.5% of the
// hits' t differ, by up to 8 ulps).
TEST(RayScene, BoundsHoldTheSceneAtEveryTime) {
    RayDevice device;
    EXPECT_TRUE(RayScene(device, TriangleMesh{}, {}).bounds().isEmpty());
    // An eyeball moving 3 units along x over the shutter: the box reaches both ends of its path.
    SceneMotion motion;
    motion.spheres = {{RaySphere{Vec3f(0, 0, -5), 1.0f, Vec3f(0, 0, 1), 0}},
                      {RaySphere{Vec3f(3, 0, -5), 1.0f, Vec3f(0, 0, 1), 0}}};
    const RayScene moving(device, TriangleMesh{}, {}, {RaySphere{Vec3f(0, 0, -5), 1.0f, Vec3f(0, 0, 1), 0}}, motion);
    const Box3d b = moving.bounds();
    EXPECT_LE(b.min.x, -1.0);
    EXPECT_GE(b.max.x, 4.0);
    EXPECT_LE(b.min.z, -6.0);
    EXPECT_GE(b.max.z, -4.0);
    EXPECT_LT(b.max.x, 4.5) << "and no further than needed";
}

TEST(RayScene, PacketsFindTheSameHitsAsSingleRays) {
    CameraGrid grid(160, 120);
    RayDevice device;
    const RayScene scene(device, grid.mesh, std::vector<uint32_t>(grid.patches, 0), grid.spheres);
    // A run that does not fill its last packet, as a tile row's may not.
    const size_t n = grid.rays.size() - 5;
    std::vector<RayHit> packed(n);
    scene.intersect_run(grid.rays.data(), n, packed.data());
    size_t found = 0, spheres = 0;
    for (size_t k = 0; k < n; ++k) {
        const RayHit one = scene.intersect(grid.rays[k]);
        ASSERT_EQ(packed[k].geometry, one.geometry) << "ray " << k;
        if (!one.found()) continue;
        ++found;
        spheres += one.geometry == RayScene::kSphereGeometry;
        EXPECT_EQ(packed[k].element, one.element) << "ray " << k;
        EXPECT_EQ(packed[k].b1, one.b1) << "ray " << k;
        EXPECT_EQ(packed[k].b2, one.b2) << "ray " << k;
        EXPECT_GT(packed[k].ng.normalized().dot(one.ng.normalized()), 0.99999f) << "ray " << k;  // its last bits too
        EXPECT_LE(std::abs(packed[k].t - one.t), 1e-6f * one.t) << "ray " << k;
        EXPECT_EQ(packed[k].ray.direction, grid.rays[k].direction);
    }
    EXPECT_GT(found, n / 4);
    EXPECT_GT(spheres, 100u);
    // Counting alone (the ceiling's measure) agrees with the hits, packed or not.
    EXPECT_EQ(scene.count_hits(grid.rays.data(), n, RayPacking::Packets8), found);
    EXPECT_EQ(scene.count_hits(grid.rays.data(), n, RayPacking::Single), found);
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
