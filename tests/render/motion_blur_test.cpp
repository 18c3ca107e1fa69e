// Motion blur and motion vectors: a patch and a sphere moving 10 px per frame measure 10 px per
// frame in the motion AOV; blur spreads an object without changing its mean intensity; a moving
// camera blurs a still object and gives it motion vectors; a closed shutter, and a shot where
// nothing moves, render exactly the still path; the shutter opens centred on the frame or on it.
#include "render/frame_renderer.h"
#include "render/integrator.h"
#include "render/shutter.h"
#include "tessellate/dice.h"
#include "support/tiny_frame.h"
#include <gtest/gtest.h>
#include <cmath>
#include <cstring>

namespace kao {
namespace {

constexpr int kWidth = test::kFrameWidth;
constexpr double kDepth = test::kFrameDepth;  // of the moving things, in front of the camera
using test::camera_at;
using test::flat_square;
using test::px_per_unit;
using test::tiny_format;

// Unlit white: a pixel's value is how much of it the surface covers.
class Glow : public SurfaceShader {
public:
    Vec3f scatter(const ShadingPoint&, const Vec3f&, const Vec3f&) const override { return Vec3f(0.0f); }
    Vec3f albedo(const ShadingPoint&) const override { return Vec3f(1.0f); }
    Vec3f emission(const ShadingPoint&, const Vec3f&) const override { return Vec3f(1.0f); }
};

double total(const Film& f) {
    double sum = 0;
    for (size_t i = 0; i < f.pixels(); ++i) sum += f.rgba[4 * i];
    return sum;
}
// Pixels of the middle row neither empty nor covered: the width of the edges across the motion.
int partial(const Film& f) {
    int n = 0;
    for (int x = 0; x < f.width; ++x) {
        const float v = f.rgba[4 * f.index(x, f.height / 2)];
        n += v > 0.02f && v < 0.98f;
    }
    return n;
}
// The x of the image's centroid of intensity.
double centroid_x(const Film& f) {
    double sum = 0, sx = 0;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            sum += f.rgba[4 * f.index(x, y)];
            sx += (x + 0.5) * f.rgba[4 * f.index(x, y)];
        }
    return sx / sum;
}
bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(Shutter, CentredOrOpeningOnTheFrame) {
    MotionBlur m;
    m.shutter = 0.5;
    m.steps = 3;
    const Shutter c = shutter_of(m, 10);
    EXPECT_EQ(c.open, 9.75);
    EXPECT_EQ(c.close, 10.25);
    EXPECT_EQ(c.step_time(1), 10.0);
    EXPECT_EQ(c.ray_time(10), 0.5f);
    m.centered = false;
    const Shutter o = shutter_of(m, 10);
    EXPECT_EQ(o.open, 10.0);
    EXPECT_EQ(o.close, 10.5);
    EXPECT_EQ(o.ray_time(10), 0.0f);
    m.shutter = 0;
    EXPECT_FALSE(shutter_of(m, 10).blurs());
}

// --- objects moving in front of a still camera (the scene's time steps) ----------------------

// A square (left, test::left_square_at) and a sphere (right), both at kDepth, shifted right by
// `shift_px` screen pixels (at kDepth).
RaySphere sphere_at(double shift_px) {
    return {Vec3f(float(1.0 + shift_px / px_per_unit()), 0.0f, float(-kDepth)), 0.4f, Vec3f(0, 0, 1), 0};
}

// The scene rendered with the objects moving `px_per_frame` over a centred shutter of
// `shutter` frames (0: still), with the motion AOV.
Film render_moving(double px_per_frame, double shutter) {
    const FilmCamera camera(camera_at(Vec3d(0.0)), tiny_format());
    DicingRate rate;
    rate.pixels = 2;
    TriangleMesh mesh = dice(test::left_square_at(0), camera.dicing_camera(), rate);
    const double open = -0.5 * shutter * px_per_frame, close = 0.5 * shutter * px_per_frame;
    SceneMotion motion;
    if (shutter > 0) {
        motion.vertices = {vertices_on(mesh, test::left_square_at(open)), vertices_on(mesh, test::left_square_at(close))};
        motion.spheres = {{sphere_at(open)}, {sphere_at(close)}};
    }
    RayDevice device;
    const RayScene scene(device, std::move(mesh), {0}, {sphere_at(0)}, std::move(motion));
    const MotionSpan span = MotionSpan::over_steps(scene, camera, camera, shutter);
    const Glow glow;
    return test::render_with_motion_aov(scene, camera, {&glow}, 32, shutter > 0 ? &span : nullptr);
}

TEST(MotionBlur, MovingPatchAndSphereMeasureTheirSpeed) {
    const Film f = render_moving(10, 0.5);
    int square_pixels = 0, sphere_pixels = 0;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            const size_t i = f.index(x, y);
            const float mx = f.motion[2 * i], my = f.motion[2 * i + 1];
            if (std::isinf(f.depth[i])) {
                ASSERT_EQ(mx, 0.0f);  // nothing seen, nothing moves
                continue;
            }
            // A point at depth z moving sideways by the square's world speed (10 px per frame
            // at kDepth) moves 10 * kDepth / z px per frame on screen.
            const double expected = 10 * kDepth / f.depth[i];
            ASSERT_NEAR(mx, expected, 0.5) << x << "," << y;
            ASSERT_NEAR(my, 0.0, 0.5) << x << "," << y;
            if (x < kWidth / 2) {
                ASSERT_NEAR(mx, 10.0, 0.5);  // the square: all at kDepth
                ++square_pixels;
            } else {
                ++sphere_pixels;
            }
        }
    EXPECT_GT(square_pixels, 200);
    EXPECT_GT(sphere_pixels, 150);
}

TEST(MotionBlur, BlurKeepsTheMeanIntensity) {
    const Film still = render_moving(0, 0), blurred = render_moving(10, 0.5);
    EXPECT_NEAR(total(blurred) / total(still), 1.0, 0.01);
    // And it did blur: 5 px of travel widen the moving edges well beyond the filter's 2 px.
    EXPECT_GE(partial(blurred), partial(still) + 4 * 3);
    EXPECT_NEAR(centroid_x(blurred), centroid_x(still), 0.1);  // centred on the frame
}

// --- a still square and a moving camera (FrameRenderer) ---------------------------------------

// A square at the origin seen from kDepth by a camera that slides right `px_per_frame` screen
// pixels per frame (at the square's depth), frames 0..20, over the square's centre at frame 10.
Shot sliding_camera_shot(double px_per_frame) {
    Shot shot = test::sliding_camera_shot(px_per_frame);
    Surface s;
    s.patches = {flat_square(Vec3d(0.0), 1.2)};
    shot.surfaces = {s};
    shot.settings.samples = 32;
    shot.settings.dicing_rate_px = 2;
    return shot;
}

FrameResult render_frame(const Shot& shot, int frame) {
    const Glow glow;
    return FrameRenderer(shot, {&glow}, {}).render(frame);
}

TEST(MotionBlur, ShutterClosedIsTheStillPathBitForBit) {
    Shot shot = sliding_camera_shot(10);
    const FrameResult closed = render_frame(shot, 10);
    EXPECT_EQ(closed.camera_steps, 1u);
    EXPECT_EQ(closed.time_steps, 1u);
    // The still path by hand: the frame's state, diced, traced from its camera alone.
    const FrameState state = evaluate(shot, build_world_surfaces(shot), 10);
    const FilmCamera camera(state.camera, shot.format);
    RayDevice device;
    const RayScene scene(device, dice(*state.network, camera.dicing_camera(), frame_dicing_rate(shot.settings)), {0});
    IntegratorSettings is;
    is.samples = shot.settings.samples;
    is.frame_key = 10;
    is.slot_part = {FramePart::Prop};
    Film still = make_film(shot.format, 0, shot.settings.aovs);
    const Glow glow;
    render_image(scene, ShutterCamera(camera), {&glow}, {}, is, still);
    EXPECT_TRUE(same_bits(closed.film.rgba, still.rgba));
    EXPECT_TRUE(same_bits(closed.film.depth, still.depth));

    // The motion AOV without blur measures frame 10 to 11 and leaves the beauty alone.
    shot.settings.aovs.motion = true;
    const FrameResult measured = render_frame(shot, 10);
    EXPECT_TRUE(same_bits(measured.film.rgba, still.rgba));
    int seen = 0;
    for (size_t i = 0; i < measured.film.pixels(); ++i) {
        if (std::isinf(measured.film.depth[i])) continue;
        ++seen;
        ASSERT_NEAR(measured.film.motion[2 * i], -10.0, 0.5);  // the camera goes right, the square left
        ASSERT_NEAR(measured.film.motion[2 * i + 1], 0.0, 0.5);
    }
    EXPECT_GT(seen, 500);
}

TEST(MotionBlur, AStillShotIgnoresTheShutter) {
    Shot shot = sliding_camera_shot(0);
    shot.camera = CameraPath({shot.camera.keys()[0]}, CameraPath::Aim::LookAt, 36, 24);
    shot.settings.aovs.motion = true;
    const FrameResult closed = render_frame(shot, 10);
    shot.settings.motion_blur.shutter = 0.5;
    shot.settings.motion_blur.steps = 4;
    const FrameResult open = render_frame(shot, 10);
    EXPECT_EQ(open.time_steps, 1u);
    EXPECT_EQ(open.camera_steps, 1u);
    EXPECT_TRUE(same_bits(open.film.rgba, closed.film.rgba));
    EXPECT_TRUE(same_bits(open.film.motion, std::vector<float>(open.film.motion.size(), 0.0f)));
}

TEST(MotionBlur, AMovingCameraBlursAStillObject) {
    Shot shot = sliding_camera_shot(10);
    shot.settings.aovs.motion = true;
    const FrameResult still = render_frame(shot, 10);
    shot.settings.motion_blur.shutter = 0.5;
    shot.settings.motion_blur.steps = 3;
    const FrameResult centred = render_frame(shot, 10);
    EXPECT_EQ(centred.camera_steps, 3u);
    EXPECT_EQ(centred.time_steps, 1u);  // the square itself does not move
    EXPECT_GE(partial(centred.film), partial(still.film) + 2 * 3);
    EXPECT_NEAR(total(centred.film) / total(still.film), 1.0, 0.01);
    EXPECT_NEAR(centroid_x(centred.film), centroid_x(still.film), 0.1);
    for (size_t i = 0; i < centred.film.pixels(); ++i) {
        if (std::isinf(centred.film.depth[i])) continue;
        ASSERT_NEAR(centred.film.motion[2 * i], -10.0, 0.5);
        ASSERT_NEAR(centred.film.motion[2 * i + 1], 0.0, 0.5);
    }
    // Opening on the frame: the image is the square's travel over the next half frame, 2.5 px
    // to the left on average.
    shot.settings.motion_blur.centered = false;
    const FrameResult opening = render_frame(shot, 10);
    EXPECT_NEAR(centroid_x(opening.film) - centroid_x(still.film), -2.5, 0.1);
}

}  // namespace
}  // namespace kao
