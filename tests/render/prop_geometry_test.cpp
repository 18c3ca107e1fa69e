// Props in the ray scene (the third Embree geometry): a hit gives the prop's interpolated
// TEXCOORD_0 and its material's shading slot; props stand still beside a mesh that moves over
// the shutter (motion AOV 0 on them, full speed on the mesh); a moving camera gives them the
// camera's motion, as any still surface; a shot of props alone renders.
#include "render/frame_renderer.h"
#include "render/integrator.h"
#include "tessellate/dice.h"
#include "support/tiny_frame.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

constexpr int kWidth = test::kFrameWidth, kHeight = test::kFrameHeight;
constexpr double kDepth = test::kFrameDepth;
using test::camera_at;
using test::px_per_unit;
using test::tiny_format;

// A square prop of side `side` centred on `c`, facing +z, with glTF texture coordinates (the
// image's top-left at the square's top-left), its two triangles of material `material`.
PropMesh prop_square(const Vec3f& c, float side, uint32_t material) {
    PropMesh m;
    const float h = side / 2;
    m.positions = {c + Vec3f(-h, -h, 0), c + Vec3f(h, -h, 0), c + Vec3f(h, h, 0), c + Vec3f(-h, h, 0)};
    m.normals.assign(4, Vec3f(0, 0, 1));
    m.texcoords = {Vec2f(0, 1), Vec2f(1, 1), Vec2f(1, 0), Vec2f(0, 0)};
    m.indices = {0, 1, 2, 0, 2, 3};
    m.triangle_material = {material, material};
    return m;
}

// Unlit: the hit's texture coordinates as red and green, and blue 1 (0.5 for slot 0), so a pixel
// shows which slot it saw and where.
class UvGlow : public SurfaceShader {
public:
    explicit UvGlow(float blue) : blue_(blue) {}
    Vec3f scatter(const ShadingPoint&, const Vec3f&, const Vec3f&) const override { return Vec3f(0.0f); }
    Vec3f albedo(const ShadingPoint&) const override { return Vec3f(1.0f); }
    Vec3f emission(const ShadingPoint& sp, const Vec3f&) const override { return Vec3f(sp.uw.x, sp.uw.y, blue_); }

private:
    float blue_;
};

// The film pixel (x, y) that sees world point `p`.
void pixel_of(const FilmCamera& camera, const Vec3d& p, int& x, int& y) {
    Vec2d r;
    ASSERT_TRUE(camera.project(p, r));
    x = int(std::floor(r.x));
    y = int(std::floor(r.y));
}

TEST(PropGeometry, AHitGivesTheTexcoordsAndTheMaterialsSlot) {
    const FilmCamera camera(camera_at(Vec3d(0.0)), tiny_format());
    RayDevice device;
    auto props = std::make_shared<const PropMesh>(prop_square(Vec3f(0, 0, -kDepth), 2.0f, 1));
    const RayScene scene(device, TriangleMesh{}, {}, {}, {}, props);
    ASSERT_TRUE(scene.props());
    IntegratorSettings settings;
    settings.samples = 1;
    settings.filter_width_px = 1e-3;  // the sample at the pixel centre
    settings.slot_part = {FramePart::Skin, FramePart::Prop};
    AovSelection aovs;
    aovs.part = true;
    Film film = make_film(tiny_format(), 0, aovs);
    const UvGlow slot0(0.5f), slot1(1.0f);
    render_image(scene, ShutterCamera(camera), {&slot0, &slot1}, {}, settings, film);
    // Three points on the square at known texture coordinates: (u, v) = (x + 1, 1 - y) / 2.
    for (const Vec2d& q : {Vec2d(-0.6, 0.5), Vec2d(0.3, -0.7), Vec2d(0.05, 0.1)}) {
        int x = 0, y = 0;
        pixel_of(camera, Vec3d(q.x, q.y, -kDepth), x, y);
        Vec3d centre;  // the world point the pixel centre sees
        const double s = 1.0 / px_per_unit();
        centre = Vec3d((x + 0.5 - kWidth / 2.0) * s, (kHeight / 2.0 - y - 0.5) * s, -kDepth);
        const float* px = &film.rgba[4 * film.index(x, y)];
        EXPECT_NEAR(px[0], (centre.x + 1) / 2, 1e-3) << x << "," << y;
        EXPECT_NEAR(px[1], (1 - centre.y) / 2, 1e-3) << x << "," << y;
        EXPECT_EQ(px[2], 1.0f) << "slot 1's shader";
        EXPECT_EQ(px[3], 1.0f);
        EXPECT_EQ(film.part[film.index(x, y)], float(FramePart::Prop));
    }
    EXPECT_EQ(film.rgba[4 * film.index(2, 2) + 3], 0.0f) << "outside the square: nothing";
}

// A square mesh (left) moving right `px_per_frame` over a centred half-frame shutter, and a still
// prop (right); the motion AOV and the beauty.
Film render_moving_mesh_and_prop(double px_per_frame) {
    const FilmCamera camera(camera_at(Vec3d(0.0)), tiny_format());
    DicingRate rate;
    rate.pixels = 2;
    TriangleMesh mesh = dice(test::left_square_at(0), camera.dicing_camera(), rate);
    SceneMotion motion;
    motion.vertices = {vertices_on(mesh, test::left_square_at(-0.25 * px_per_frame)),
                       vertices_on(mesh, test::left_square_at(0.25 * px_per_frame))};
    RayDevice device;
    auto props = std::make_shared<const PropMesh>(prop_square(Vec3f(1, 0, -kDepth), 0.8f, 1));
    const RayScene scene(device, std::move(mesh), {0}, {}, std::move(motion), props);
    const MotionSpan span = MotionSpan::over_steps(scene, camera, camera, 0.5);
    const UvGlow slot0(0.5f), slot1(1.0f);
    return test::render_with_motion_aov(scene, camera, {&slot0, &slot1}, 16, &span);
}

TEST(PropGeometry, PropsStandStillWhileTheMeshMoves) {
    const Film f = render_moving_mesh_and_prop(10);
    int mesh_pixels = 0, prop_pixels = 0;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            const size_t i = f.index(x, y);
            if (std::isinf(f.depth[i])) continue;
            if (x < kWidth / 2) {
                ASSERT_NEAR(f.motion[2 * i], 10.0, 0.5) << x << "," << y;
                ++mesh_pixels;
            } else {
                ASSERT_EQ(f.motion[2 * i], 0.0f) << x << "," << y;
                ASSERT_EQ(f.motion[2 * i + 1], 0.0f) << x << "," << y;
                ++prop_pixels;
            }
        }
    EXPECT_GT(mesh_pixels, 200);
    EXPECT_GT(prop_pixels, 200);
    // The prop is sharp: every sample at every shutter time hits it in its middle row.
    int partial = 0;
    for (int x = kWidth / 2; x < kWidth; ++x) {
        const float a = f.rgba[4 * f.index(x, kHeight / 2) + 3];
        partial += a > 0.02f && a < 0.98f;
    }
    EXPECT_LE(partial, 4) << "two edges, each at most the 2 px filter wide";
}

// Frames 0..20 of a camera sliding right `px_per_frame` over a prop-only shot.
Shot sliding_camera_over_a_prop(double px_per_frame) {
    Shot shot = test::sliding_camera_shot(px_per_frame);
    Prop prop;
    prop.mesh = prop_square(Vec3f(0.0f), 1.2f, 0);
    prop.materials.resize(1);
    shot.props = {prop};
    shot.settings.samples = 8;
    shot.settings.aovs.motion = true;
    shot.settings.aovs.part = true;
    return shot;
}

TEST(PropGeometry, ACameraMovingOverAPropGivesItTheCamerasMotion) {
    Shot shot = sliding_camera_over_a_prop(6);
    const UvGlow glow(1.0f);
    for (const double shutter : {0.0, 0.5}) {
        shot.settings.motion_blur.shutter = shutter;
        const FrameResult r = FrameRenderer(shot, {&glow}, {}).render(10);
        const Film& f = r.film;
        EXPECT_EQ(r.time_steps, 1u) << "nothing in the scene deforms";
        const size_t centre = f.index(kWidth / 2, kHeight / 2);
        EXPECT_EQ(f.part[centre], float(FramePart::Prop));
        EXPECT_NEAR(f.motion[2 * centre], -6.0, 0.05) << "shutter " << shutter << ": the camera goes right, the prop left";
        EXPECT_NEAR(f.motion[2 * centre + 1], 0.0, 0.05);
        EXPECT_EQ(f.rgba[4 * centre + 3], 1.0f);
    }
}

}  // namespace
}  // namespace kao
