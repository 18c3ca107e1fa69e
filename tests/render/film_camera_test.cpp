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
