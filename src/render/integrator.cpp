// Integrator: emission + direct light from every emitter, per pixel, per sample (each at its
// shutter time); shadow catchers; the pixel-centre data AOVs.
#include "render/integrator.h"
#include "render/sampler.h"
#include "render/sampling.h"
#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <algorithm>
#include <atomic>
#include <cmath>

namespace kao {

namespace {

constexpr int kTile = 16;

// A tent filter's inverse CDF on [-1, 1]: samples distributed as the filter (weights all 1).
float sample_tent(float u) {
    return u < 0.5f ? std::sqrt(2.0f * u) - 1.0f : 1.0f - std::sqrt(2.0f - 2.0f * u);
}

// What one camera sample brings back.
struct SampleValue {
    Vec3f rgb{0, 0, 0};
    float alpha = 0;
    Vec3f albedo{0, 0, 0};
    float shadow = 0;
};

struct Lighting {
    const RayScene& scene;
    const std::vector<const SurfaceShader*>& shaders;
    const std::vector<const Emitter*>& emitters;
    bool background_visible;
};

float luminance(const Vec3f& c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

float power_heuristic(float a, float b) { return a * a / (a * a + b * b); }

Vec3f mul(const Vec3f& a, const Vec3f& b) { return Vec3f(a.x * b.x, a.y * b.y, a.z * b.z); }

// What one strategy's sample brings: the light if unshadowed, and the same regardless of shadow.
struct LightContribution {
    Vec3f lit{0, 0, 0}, all{0, 0, 0};
};

// One sample of emitter `e` by the emitter's own strategy, weighted against the shader's
// (`mis`: the emitter is also found by shader sampling).
void sample_emitter(const Lighting& L, const Emitter& e, bool mis, const ShadingPoint& sp, const SurfaceShader& shader,
                    const Vec3f& wo, const Vec3f& origin, const Vec2f& u, LightContribution& c, uint64_t& rays) {
    const LightSample ls = e.sample(sp.p, sp.n, u);
    if (ls.weight == Vec3f(0.0f) || ls.wi.dot(sp.ng) <= 0.0f) return;
    Vec3f f = shader.scatter(sp, ls.wi, wo);
    if (f == Vec3f(0.0f)) return;
    if (mis && !ls.delta) f *= power_heuristic(ls.pdf, shader.direction_pdf(sp, wo, ls.wi));
    const Vec3f v = mul(f, ls.weight);
    c.all += v;
    ++rays;
    const float tfar = std::isinf(ls.distance) ? INFINITY : ls.distance * (1.0f - 1e-4f);
    if (!L.scene.occluded(Ray{origin, ls.wi, tfar, sp.time})) c.lit += v;
}

// One sample of the shader's reflection that escapes to emitter `e` (sky, environment).
void sample_shader(const Lighting& L, const Emitter& e, const ShadingPoint& sp, const SurfaceShader& shader,
                   const Vec3f& wo, const Vec3f& origin, const Vec2f& u, LightContribution& c, uint64_t& rays) {
    Vec3f wi;
    const float pdf = shader.sample_direction(sp, wo, u, wi);
    if (pdf <= 0.0f || wi.dot(sp.ng) <= 0.0f) return;
    const Vec3f le = e.escaped(wi);
    if (le == Vec3f(0.0f)) return;
    const Vec3f f = shader.scatter(sp, wi, wo);
    if (f == Vec3f(0.0f)) return;
    const Vec3f v = mul(f, le) * (power_heuristic(pdf, e.pdf(sp.p, sp.n, wi)) / pdf);
    c.all += v;
    ++rays;
    if (!L.scene.occluded(Ray{origin, wi, INFINITY, sp.time})) c.lit += v;
}

// Direct light at a hit: each emitter's own number of samples, averaged; lights that escaping
// rays see get as many shader samples beside them (multiple importance sampling). With
// `unshadowed`, also the same sum without occlusion (what a shadow catcher compares against).
Vec3f direct_light(const Lighting& L, const ShadingPoint& sp, const SurfaceShader& shader, const Vec3f& wo,
                   const Vec3f& origin, const PixelSampler& ps, uint32_t s, uint64_t& rays, Vec3f* unshadowed) {
    Vec3f total(0.0f);
    for (size_t k = 0; k < L.emitters.size(); ++k) {
        const Emitter& e = *L.emitters[k];
        const bool mis = e.seen_by_escaping_rays();
        const uint32_t n = uint32_t(std::max(1, e.samples));
        const uint32_t pair = PixelSampler::kFirstEmitterPair + 2 * uint32_t(k);
        LightContribution c;
        for (uint32_t j = 0; j < n; ++j) {
            sample_emitter(L, e, mis, sp, shader, wo, origin, ps.get_2d(s * n + j, pair), c, rays);
            if (mis) sample_shader(L, e, sp, shader, wo, origin, ps.get_2d(s * n + j, pair + 1), c, rays);
        }
        total += c.lit / float(n);
        if (unshadowed) *unshadowed += c.all / float(n);
    }
    return total;
}

SampleValue shade_sample(const Lighting& L, const Vec3f& o, const Vec3f& d, float time, const PixelSampler& ps,
                         uint32_t s, uint64_t& rays) {
    const RayHit hit = L.scene.intersect(Ray{o, d, INFINITY, time});
    ++rays;
    SampleValue v;
    if (!hit.found()) {
        if (!L.background_visible) return v;
        for (const Emitter* e : L.emitters)
            if (e->visible_in_background()) v.rgb += e->escaped(d);
        v.alpha = 1.0f;
        return v;
    }
    const ShadingPoint sp = L.scene.shading_point(hit);
    const SurfaceShader& shader = *L.shaders[sp.surface];
    const Vec3f wo = -d;
    // Offset along the geometric normal, scaled to the hit's magnitude (float precision).
    const float eps = 1e-4f * std::max(1.0f, std::max({std::abs(sp.p.x), std::abs(sp.p.y), std::abs(sp.p.z)}));
    const Vec3f origin = sp.shadow_origin + sp.ng * eps;
    if (shader.shadow_catcher()) {
        // Invisible in RGB; alpha and the matte are the fraction of its light that is blocked.
        Vec3f unshadowed(0.0f);
        const float lit = luminance(direct_light(L, sp, shader, wo, origin, ps, s, rays, &unshadowed));
        const float all = luminance(unshadowed);
        v.shadow = all > 0.0f ? std::clamp(1.0f - lit / all, 0.0f, 1.0f) : 0.0f;
        v.alpha = v.shadow;
        return v;
    }
    v.rgb = shader.emission(sp, wo) + direct_light(L, sp, shader, wo, origin, ps, s, rays, nullptr);
    v.albedo = shader.albedo(sp);
    v.alpha = 1.0f;
    return v;
}

// The data AOVs of one pixel from the ray through its centre, from the frame's own camera at the
// frame's own time: Z, N, P, partId and motion.
void centre_aovs(const RayScene& scene, const FilmCamera& camera, const IntegratorSettings& settings,
                 const MotionSpan* motion, int x, int y, Film& film, uint64_t& rays) {
    Vec3f o, d;
    camera.generate_ray(x + film.x0 + 0.5, y + film.y0 + 0.5, o, d);
    const RayHit hit = scene.intersect(Ray{o, d, INFINITY, settings.frame_time});
    ++rays;
    if (!hit.found()) return;
    const size_t i = film.index(x, y);
    const ShadingPoint sp = scene.shading_point(hit);
    film.depth[i] = float(camera.view_depth(Vec3d(sp.p)));
    if (!film.normal.empty()) std::copy(&sp.n.x, &sp.n.x + 3, &film.normal[3 * i]);
    if (!film.position.empty()) std::copy(&sp.p.x, &sp.p.x + 3, &film.position[3 * i]);
    if (!film.part.empty() && sp.surface < settings.slot_part.size()) film.part[i] = float(settings.slot_part[sp.surface]);
    if (!film.motion.empty() && motion) {
        const Vec2f m = motion_of_hit(*motion, scene, hit, sp.p);
        film.motion[2 * i] = m.x;
        film.motion[2 * i + 1] = m.y;
    }
}

}  // namespace

int overscan_pixels(int side, double overscan_percent) { return int(std::lround(side * overscan_percent / 100.0)); }

Film make_film(const Format& format, double overscan_percent, const AovSelection& aovs) {
    const int ox = overscan_pixels(format.width, overscan_percent);
    const int oy = overscan_pixels(format.height, overscan_percent);
    Film film(format.width + 2 * ox, format.height + 2 * oy, -ox, -oy, format.width, format.height);
    const size_t n = film.pixels();
    if (aovs.normal) film.normal.assign(3 * n, 0.0f);
    if (aovs.position) film.position.assign(3 * n, 0.0f);
    if (aovs.motion) film.motion.assign(2 * n, 0.0f);
    if (aovs.albedo) film.albedo.assign(3 * n, 0.0f);
    if (aovs.part) film.part.assign(n, 0.0f);
    if (aovs.shadow) film.shadow.assign(n, 0.0f);
    return film;
}

void render_image(const RayScene& scene, const ShutterCamera& camera, const std::vector<const SurfaceShader*>& shaders,
                  const std::vector<const Emitter*>& emitters, const IntegratorSettings& settings, Film& film,
                  RenderStats* stats, const MotionSpan* motion) {
    bool background = false;
    for (const Emitter* e : emitters) background = background || e->visible_in_background();
    const Lighting L{scene, shaders, emitters, background};
    std::atomic<uint64_t> total_rays{0};
    const float radius = float(0.5 * settings.filter_width_px);
    const int n = std::max(1, settings.samples);
    const bool blur = camera.steps() > 1 || scene.mesh_steps() > 1 || scene.sphere_steps() > 1;
    tbb::parallel_for(
        tbb::blocked_range2d<int>(0, film.height, kTile, 0, film.width, kTile),
        [&](const tbb::blocked_range2d<int>& tile) {
            if (settings.stop && settings.stop->requested()) return;
            uint64_t rays = 0;
            for (int y = tile.rows().begin(); y < tile.rows().end(); ++y) {
                for (int x = tile.cols().begin(); x < tile.cols().end(); ++x) {
                    // The sampler is keyed by display raster position, so overscan never changes
                    // the pixels inside the display window.
                    const int rx = x + film.x0, ry = y + film.y0;
                    const PixelSampler ps(settings.frame_key, rx, ry);
                    SampleValue sum;
                    for (int s = 0; s < n; ++s) {
                        const Vec2f u = ps.get_2d(uint32_t(s), PixelSampler::kPixelPair);
                        // Stratified over the shutter: the time pair's first dimension.
                        const float time = blur ? ps.get_2d(uint32_t(s), PixelSampler::kTimePair).x : 0.0f;
                        Vec3f o, d;
                        camera.generate_ray(rx + 0.5 + radius * sample_tent(u.x), ry + 0.5 + radius * sample_tent(u.y), time,
                                            o, d);
                        const SampleValue v = shade_sample(L, o, d, time, ps, uint32_t(s), rays);
                        sum.rgb += v.rgb;
                        sum.alpha += v.alpha;
                        sum.albedo += v.albedo;
                        sum.shadow += v.shadow;
                    }
                    const size_t i = film.index(x, y);
                    const float inv = 1.0f / float(n);
                    float* px = &film.rgba[4 * i];
                    px[0] = sum.rgb.x * inv;
                    px[1] = sum.rgb.y * inv;
                    px[2] = sum.rgb.z * inv;
                    px[3] = sum.alpha * inv;
                    if (!film.albedo.empty())
                        for (int c = 0; c < 3; ++c) film.albedo[3 * i + size_t(c)] = sum.albedo[c] * inv;
                    if (!film.shadow.empty()) film.shadow[i] = sum.shadow * inv;
                    centre_aovs(scene, camera.at_frame(), settings, motion, x, y, film, rays);
                }
            }
            total_rays += rays;
        });
    throw_if_stopped(settings.stop);
    if (stats) stats->rays = total_rays;
}

}  // namespace kao
