// The integrator: a shadow catcher is invisible in RGB and its alpha and `shadow` matte are the
// light it loses; light sampling and shader sampling together (MIS) estimate a uniform sky's
// reflection without bias, for a diffuse and for a glossy shader, and an environment image's; partId and the pixel-centre
// data AOVs name what was hit.
#include "render/integrator.h"
#include "render/distant_emitter.h"
#include "render/environment_emitter.h"
#include "render/sky_emitter.h"
#include "shaders/prop.h"
#include "shaders/shadow_catcher.h"
#include "tessellate/dice.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

// A flat square patch: corner + s * edge_u + t * edge_v.
BiquarticPatch flat_patch(const Vec3d& corner, const Vec3d& edge_u, const Vec3d& edge_v) {
    BiquarticPatch::Net net;
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) net[size_t(j * 5 + i)] = corner + edge_u * (i / 4.0) + edge_v * (j / 4.0);
    return BiquarticPatch(net);
}

struct TestFrame {
    FilmCamera camera;
    Film film;
};

// Renders the patches (slot i = patch i) through a camera at `eye` looking at the origin.
TestFrame render(const std::vector<BiquarticPatch>& patches, const std::vector<const SurfaceShader*>& shaders,
                 const std::vector<const Emitter*>& emitters, const Vec3d& eye, int samples, AovSelection aovs = {},
                 bool cull = true, RenderStats* stats = nullptr) {
    CameraState cs;
    cs.camera_to_world = look_at_matrix(eye, Vec3d(0, 0, 0), 0);
    cs.focal_mm = 30;
    const Format format{96, 64, 1.0};
    const FilmCamera camera(cs, format);
    const PatchNetwork net(patches);
    DicingRate rate;
    rate.pixels = 2;
    std::vector<uint32_t> slots;
    for (uint32_t i = 0; i < patches.size(); ++i) slots.push_back(i);
    RayDevice device;
    const RayScene scene(device, dice(net, camera.dicing_camera(), rate), slots);
    IntegratorSettings settings;
    settings.samples = samples;
    settings.slot_part = std::vector<FramePart>(patches.size(), FramePart::Prop);
    settings.cull_outside_scene = cull;
    Film film = make_film(format, 0.0, aovs);
    render_image(scene, ShutterCamera(camera), shaders, emitters, settings, film, stats);
    return {camera, std::move(film)};
}

TEST(Integrator, TilesOutsideTheScenesBoxTraceNothingAndChangeNothing) {
    // A small square seen from the side of the frame, under a visible sky and a sun: the tiles its
    // projected box misses are culled, and the film (beauty and data AOVs) is the one the traced
    // rays give, to the bit.
    const std::vector<BiquarticPatch> patches = {flat_patch(Vec3d(0.2, -0.1, 0), Vec3d(0.5, 0, 0), Vec3d(0, 0.5, 0.1))};
    const PropShader prop(Vec3f(0.5f), SpecularLobe{0.04f, 0.4f});
    const DistantEmitter sun(Vec3f(0.3f, 1, 0.5f).normalized(), Vec3f(2.0f), 0.05f, 1);
    const SkyEmitter sky(Vec3f(0.2f, 0.3f, 0.5f), true, 1);
    AovSelection aovs;
    aovs.position = aovs.normal = aovs.albedo = true;
    RenderStats culled, traced;
    const TestFrame a = render(patches, {&prop}, {&sun, &sky}, Vec3d(0.4, 0.3, 3), 4, aovs, true, &culled);
    const TestFrame b = render(patches, {&prop}, {&sun, &sky}, Vec3d(0.4, 0.3, 3), 4, aovs, false, &traced);
    EXPECT_GT(culled.culled.rays, culled.camera.rays) << "most of the frame is sky";
    EXPECT_EQ(traced.culled.rays, 0u);
    EXPECT_EQ(culled.camera.rays + culled.culled.rays / 5 * 4, traced.camera.rays)
        << "4 camera rays and 1 pixel-centre ray per culled pixel";
    EXPECT_EQ(a.film.rgba, b.film.rgba);
    EXPECT_EQ(a.film.depth, b.film.depth);
    EXPECT_EQ(a.film.position, b.film.position);
    EXPECT_EQ(a.film.normal, b.film.normal);
    EXPECT_EQ(a.film.albedo, b.film.albedo);
    size_t hit = 0;
    for (float z : a.film.depth) hit += std::isfinite(z);
    EXPECT_GT(hit, 100u) << "the square is in the frame";
}

TEST(Integrator, ShadowCatcherGivesOnlyTheShadowItReceives) {
    // A 4 x 4 catcher on y = 0, a 1 x 1 occluder at y = 0.5 above its middle, the sun overhead.
    const std::vector<BiquarticPatch> patches = {flat_patch(Vec3d(-2, 0, -2), Vec3d(4, 0, 0), Vec3d(0, 0, 4)),
                                                 flat_patch(Vec3d(-0.5, 0.5, -0.5), Vec3d(1, 0, 0), Vec3d(0, 0, 1))};
    const ShadowCatcherShader catcher;
    const PropShader prop(Vec3f(0.5f), SpecularLobe{0.0f, 0.5f});
    const DistantEmitter sun(Vec3f(0, 1, 0), Vec3f(2.0f), 0.0f, 1);
    AovSelection aovs;
    aovs.position = aovs.shadow = true;
    const TestFrame f = render(patches, {&catcher, &prop}, {&sun}, Vec3d(0, 1.8, 3.5), 4, aovs);
    // Which surface the pixel centre sees: 0 nothing, 1 catcher, 2 occluder.
    auto seen = [&](int x, int y) {
        const size_t i = f.film.index(x, y);
        if (std::isinf(f.film.depth[i])) return 0;
        return std::abs(f.film.position[3 * i + 1]) < 1e-3f ? 1 : 2;
    };
    // Pixels whose filter footprint (a pixel around the centre) sees one surface only.
    auto uniform = [&](int x, int y) {
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if (seen(x + dx, y + dy) != seen(x, y)) return false;
        return true;
    };
    int shadowed = 0, open = 0, occluder = 0;
    for (int y = 1; y + 1 < f.film.height; ++y) {
        for (int x = 1; x + 1 < f.film.width; ++x) {
            const size_t i = f.film.index(x, y);
            if (!uniform(x, y)) continue;
            const float* p = &f.film.position[3 * i];
            const float* c = &f.film.rgba[4 * i];
            if (std::isinf(f.film.depth[i])) continue;
            if (std::abs(p[1] - 0.5f) < 1e-3f) {  // the occluder: an ordinary lit surface
                ++occluder;
                if (std::abs(p[0]) < 0.25f && std::abs(p[2]) < 0.25f) {
                    EXPECT_FLOAT_EQ(c[3], 1.0f);
                }
                continue;
            }
            ASSERT_LT(std::abs(p[1]), 1e-3f);
            const bool under = std::abs(p[0]) < 0.3f && std::abs(p[2]) < 0.3f;
            const bool clear = (std::abs(p[0]) > 0.75f || std::abs(p[2]) > 0.75f) && std::abs(p[0]) < 1.8f && std::abs(p[2]) < 1.8f;
            if (!under && !clear) continue;
            EXPECT_EQ(c[0], 0.0f);  // never seen in RGB
            EXPECT_EQ(c[1], 0.0f);
            EXPECT_EQ(c[2], 0.0f);
            if (under) {
                ++shadowed;
                EXPECT_FLOAT_EQ(c[3], 1.0f) << x << "," << y;
                EXPECT_FLOAT_EQ(f.film.shadow[i], 1.0f);
            } else {
                ++open;
                EXPECT_EQ(c[3], 0.0f) << x << "," << y;
                EXPECT_EQ(f.film.shadow[i], 0.0f);
            }
        }
    }
    EXPECT_GT(shadowed, 20);
    EXPECT_GT(open, 100);
    EXPECT_GT(occluder, 20);
}

// The mean radiance of the pixels that see the plane's middle.
float mean_red(const TestFrame& f) {
    double sum = 0;
    int n = 0;
    for (int y = 16; y < 48; ++y)
        for (int x = 24; x < 72; ++x) sum += f.film.rgba[4 * f.film.index(x, y)], ++n;
    return float(sum / n);
}

// The reference: the integral of the shader's scatter over the hemisphere toward a uniform sky
// of radiance 1, by a fine midpoint rule in (cos theta, phi).
float sky_reflection(const SurfaceShader& shader, const Vec3f& wo) {
    ShadingPoint sp;
    sp.n = sp.ng = Vec3f(0, 1, 0);
    double sum = 0;
    const int nt = 800, np = 400;
    for (int i = 0; i < nt; ++i) {
        const double c = (i + 0.5) / nt, s = std::sqrt(1 - c * c);
        for (int j = 0; j < np; ++j) {
            const double phi = 2 * kPi * (j + 0.5) / np;
            const Vec3f wi(float(s * std::cos(phi)), float(c), float(s * std::sin(phi)));
            sum += shader.scatter(sp, wi, wo).x;
        }
    }
    return float(sum * (2 * kPi) / (double(nt) * np));
}

TEST(Integrator, UniformSkyIsEstimatedWithoutBiasForDiffuseAndGlossyShaders) {
    const std::vector<BiquarticPatch> plane = {flat_patch(Vec3d(-3, 0, -3), Vec3d(0, 0, 6), Vec3d(6, 0, 0))};
    const SkyEmitter sky(Vec3f(1.0f), false, 2);
    const Vec3d eye(0, 2.0, 2.0);
    const Vec3f wo = to_float(eye.normalized());  // the view direction at the middle, near enough
    const PropShader diffuse(Vec3f(0.5f), SpecularLobe{0.0f, 0.5f});
    EXPECT_NEAR(mean_red(render(plane, {&diffuse}, {&sky}, eye, 64)), 0.5f, 0.005f);
    const PropShader glossy(Vec3f(0.3f), SpecularLobe{0.04f, 0.25f});
    const float expected = sky_reflection(glossy, wo);
    EXPECT_GT(expected, 0.3f * 0.9f);  // the lobe adds to what the base loses
    EXPECT_NEAR(mean_red(render(plane, {&glossy}, {&sky}, eye, 64)), expected, 0.01f * expected);
}

// An environment image through light and shader sampling (MIS with its texel density): a
// constant one reflects as the uniform sky does; one bright on the left half (the z < 0
// hemisphere) and dim on the right gives a diffuse plane facing up pi (A + B) / 2 of irradiance.
TEST(Integrator, EnvironmentIsEstimatedWithoutBiasThroughMis) {
    const std::vector<BiquarticPatch> plane = {flat_patch(Vec3d(-3, 0, -3), Vec3d(0, 0, 6), Vec3d(6, 0, 0))};
    const Vec3d eye(0, 2.0, 2.0);
    Image constant{16, 8, std::vector<float>(16 * 8 * 3, 1.0f)};
    const EnvironmentEmitter uniform(constant, 1, 0.3f, false, 2);
    const PropShader glossy(Vec3f(0.3f), SpecularLobe{0.04f, 0.25f});
    const float expected = sky_reflection(glossy, to_float(eye.normalized()));
    EXPECT_NEAR(mean_red(render(plane, {&glossy}, {&uniform}, eye, 64)), expected, 0.01f * expected);
    Image halves{16, 8, std::vector<float>(16 * 8 * 3, 0.5f)};
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            for (int c = 0; c < 3; ++c) halves.rgb[size_t(3 * (16 * y + x) + c)] = 3.0f;
    const EnvironmentEmitter two_valued(halves, 1, 0, false, 2);
    const PropShader diffuse(Vec3f(0.5f), SpecularLobe{0.0f, 0.5f});
    const float radiance = 0.5f / float(kPi) * float(kPi) * (3.0f + 0.5f) / 2;
    EXPECT_NEAR(mean_red(render(plane, {&diffuse}, {&two_valued}, eye, 64)), radiance, 0.01f * radiance);
}

}  // namespace
}  // namespace kao
