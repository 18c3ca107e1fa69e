// Deformation blur on an animated face: the demo shot's blink (its lids closing at frame 11),
// seen by a still camera. The face is diced once and its vertices re-evaluated at the shutter's
// steps; the motion AOV shows the upper lids moving down and the lower lids up, nothing else on
// the face moving, and the blur changes the picture only around the eyes; without blur the
// motion AOV still sees the lids move (from the frame to the next).
#include "batch/shot_binding.h"
#include "io/shot_file.h"
#include "support/demo_face_shot.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

TEST(MotionBlurFace, TheBlinkBlursTheLidsAndOnlyThem) {
    DecodedPhotos photos;
    Shot shot = test::demo_face_shot(160, 90, photos);
    shot.settings.samples = 4;
    shot.settings.aovs.motion = true;
    shot.camera = CameraPath({shot.camera.keys()[1]}, shot.camera.aim(), 36, 24);  // still
    const ShotBinding bound = bind_shot(shot, photos);  // binds by reference: the shutter below is seen
    const FrameResult still = bound.renderer()->render(11);
    shot.settings.motion_blur.shutter = 0.5;
    shot.settings.motion_blur.steps = 3;
    const FrameResult blurred = bound.renderer()->render(11);
    EXPECT_EQ(blurred.time_steps, 3u);
    EXPECT_EQ(blurred.camera_steps, 1u);
    EXPECT_EQ(blurred.triangles, still.triangles);  // diced once, at the frame

    // The eyes on screen, and how far (in pixels) a pixel is from the nearer one.
    const FilmCamera camera(shot.camera.at(11), shot.format);
    const WorldSurfaces world = build_world_surfaces(shot, 11);
    Vec2d eye[2];
    double radius_px = 0;
    for (int k = 0; k < 2; ++k) {
        const WorldSphere& s = world.spheres[size_t(k)];
        ASSERT_TRUE(camera.project(s.center, eye[k]));
        radius_px = camera.focal_px() * s.radius / camera.view_depth(s.center);
    }
    const Film& f = blurred.film;
    int moving = 0, face = 0, moving_unblurred = 0;
    double far_change = 0, near_change = 0;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            const size_t i = f.index(x, y);
            const Vec2d p(x + 0.5, y + 0.5);
            const int k = (p - eye[0]).length() < (p - eye[1]).length() ? 0 : 1;
            const double from_eye = (p - eye[k]).length();
            double change = 0;
            for (int c = 0; c < 4; ++c) change += std::abs(f.rgba[4 * i + c] - still.film.rgba[4 * i + c]);
            (from_eye > 3 * radius_px ? far_change : near_change) += change;
            if (std::isinf(f.depth[i])) continue;
            ++face;
            // Without blur the AOV measures frame 11 to 12 on the same pixels: the lids again.
            moving_unblurred += std::abs(still.film.motion[2 * i + 1]) >= 0.3f && from_eye < 2 * radius_px;
            const float my = f.motion[2 * i + 1];
            if (std::abs(my) < 0.3f) continue;
            ++moving;
            EXPECT_LT(from_eye, 2 * radius_px) << x << "," << y;  // only the lids move
            // Closing: above the eye's centre down (raster y grows downward, the AOV's upward).
            if (std::abs(p.y - eye[k].y) > 0.3 * radius_px) {
                EXPECT_EQ(my < 0, p.y < eye[k].y) << x << "," << y;
            }
        }
    EXPECT_GT(moving, 20);
    EXPECT_LT(moving, face / 10);
    EXPECT_GT(moving_unblurred, 20);
    EXPECT_GT(near_change, 1.0);
    EXPECT_LT(far_change, 0.01 * near_change);
}

}  // namespace
}  // namespace kao
