// FilmCamera: horizontal-fit focal length, rays through pixels, and a worldToNDC that agrees
// with the rays (OpenEXR's convention: (0,0) upper left, (1,1) lower right of the display window).
#include "render/film_camera.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

CameraState state(const Vec3d& eye, const Vec3d& target, double focal) {
    CameraState s;
    s.camera_to_world = look_at_matrix(eye, target, 0);
    s.focal_mm = focal;
    s.filmback_w_mm = 36;
    s.filmback_h_mm = 24;
    return s;
}

TEST(FilmCamera, HorizontalFitFieldOfView) {
    const Format f{1000, 500, 1.0};
    const FilmCamera cam(state(Vec3d(0, 0, 0), Vec3d(0, 0, -1), 18), f);
    // 18 mm on a 36 mm filmback: 90 degrees horizontally, whatever the image height.
    Vec3f o, d;
    cam.generate_ray(1000, 250, o, d);
    EXPECT_NEAR(std::atan2(d.x, -d.z) * 180 / kPi, 45.0, 1e-4);
    cam.generate_ray(500, 0, o, d);
    EXPECT_NEAR(std::atan2(d.y, -d.z) * 180 / kPi, std::atan(0.5) * 180 / kPi, 1e-4);
}

TEST(FilmCamera, ABoxProjectsInsideItsCornersRectangle) {
    const Format f{640, 360, 1.0};
    const FilmCamera cam(state(Vec3d(1, 2, 5), Vec3d(0, 0.3, 0), 42), f);
    const Box3d box(Vec3d(-0.5, 0.1, -0.3), Vec3d(0.4, 0.9, 0.6));
    Imath::Box2d rect;
    ASSERT_TRUE(cam.project_box(box, rect));
    // Points all through the box, its corners included, land inside; the rectangle is tight.
    Imath::Box2d seen;
    for (double a : {0.0, 0.3, 1.0})
        for (double b : {0.0, 0.6, 1.0})
            for (double c : {0.0, 0.5, 1.0}) {
                Vec2d r;
                ASSERT_TRUE(cam.project(box.min + (box.max - box.min) * Vec3d(a, b, c), r));
                EXPECT_TRUE(rect.intersects(r)) << r;
                seen.extendBy(r);
            }
    EXPECT_NEAR(seen.min.x, rect.min.x, 1e-9);
    EXPECT_NEAR(seen.max.y, rect.max.y, 1e-9);
    // A box reaching behind the camera has no rectangle.
    EXPECT_FALSE(cam.project_box(Box3d(Vec3d(-1, -1, -1), Vec3d(2, 3, 8)), rect));
}

TEST(FilmCamera, WorldToNdcAgreesWithTheRays) {
    const Format f{640, 360, 1.0};
    const FilmCamera cam(state(Vec3d(1, 2, 5), Vec3d(0, 0.3, 0), 42), f);
    for (double x : {0.5, 100.25, 639.5})
        for (double y : {0.5, 200.0, 359.5}) {
            Vec3f o, d;
            cam.generate_ray(x, y, o, d);
            const Vec3d p = Vec3d(o) + Vec3d(d) * 3.7;
            Vec3d ndc;
            cam.world_to_ndc().multVecMatrix(p, ndc);
            EXPECT_NEAR(ndc.x, x / f.width, 1e-5);
            EXPECT_NEAR(ndc.y, y / f.height, 1e-5);
        }
}

TEST(FilmCamera, ViewDepthIsAlongTheAxis) {
    const FilmCamera cam(state(Vec3d(0, 0, 10), Vec3d(0, 0, 0), 35), Format{64, 64, 1.0});
    EXPECT_NEAR(cam.view_depth(Vec3d(3, -2, 1)), 9.0, 1e-12);
}

}  // namespace
}  // namespace kao
