// Integrator: emission + direct light from every emitter, per pixel, per sample (each at its
// shutter time); shadow catchers; the pixel-centre data AOVs. A tile's camera rays are made in
// (pixel, sample) order a run at a time, traced in packets and shaded in that same order; the
// run's shadow rays wait in a LightBatch and are traced together, and every sample's light is
// summed in the order it would have been had each ray been traced alone.
#include "render/integrator.h"
#include "base/stopwatch.h"
#include "render/sampler.h"
#include "render/sampling.h"
#include "image/overscan.h"
#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>
#include <vector>
#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

namespace kao {

namespace {

constexpr int kTile = 16;
// Camera rays made and traced together before they are shaded: 32 packets of 8 (a 16 x 16 tile
// at one sample, a row of it at 16), so the BVH's nodes near the tile stay in cache between them.
constexpr size_t kRun = 256;

// A clock cheap enough to time one shadow ray (a few hundred nanoseconds): the time-stamp
// counter where there is one, turned into seconds against steady_clock over the whole frame.
uint64_t ticks() {
#if defined(__x86_64__) || defined(__i386__)
    return __rdtsc();
#else
    return uint64_t(std::chrono::steady_clock::now().time_since_epoch().count());
#endif
}

enum RayKind { kCameraRays, kCentreRays, kShadowRays, kEnvironmentRays, kCameraMaking, kCulledRays, kRayKinds };

// One tile's rays by kind, and with `timed` the ticks spent tracing them.
struct RayTally {
    bool timed = false;
    uint64_t rays[kRayKinds] = {};
    uint64_t spent[kRayKinds] = {};

    uint64_t start() const { return timed ? ticks() : 0; }
    void count(RayKind kind, uint64_t n) { rays[kind] += n; }  // rays not traced: no time
    void stop(RayKind kind, uint64_t count, uint64_t t0) {
        rays[kind] += count;
        if (timed) spent[kind] += ticks() - t0;
    }
};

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
    int max_light_samples;  // 0: each emitter's own count
    const std::vector<const IrradianceSH*>& irradiance;  // IntegratorSettings::emitter_irradiance

    const IrradianceSH* irradiance_of(size_t emitter) const {
        return emitter < irradiance.size() ? irradiance[emitter] : nullptr;
    }
};

float luminance(const Vec3f& c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

float power_heuristic(float a, float b) { return a * a / (a * a + b * b); }

// A run's light samples waiting for their shadow rays. Every camera sample's direct light is a
// list of terms, one per emitter in the emitters' order; a term is a light with rays (its samples'
// entries, each a value and a shadow ray) or one without (the preview's irradiance: a value).
// The run's shadow rays toward lights at a position or direction are traced together in packets
// (neighbouring hits toward one light: coherent), the environment's one by one (incoherent);
// then each sample's terms are summed in the order a one-by-one trace would have summed them.
struct LightEntry {
    Vec3f value;
    RayKind kind;    // kShadowRays or kEnvironmentRays
    uint32_t ray;    // its index among the run's rays of that kind
};
struct LightTerm {
    Vec3f fixed{0, 0, 0};  // no rays: the value itself
    float samples = 0;     // with rays: what the sum is divided by (0: a fixed term)
    uint32_t first = 0, count = 0;  // its entries
};
struct LightBatch {
    std::vector<LightEntry> entries;
    std::vector<LightTerm> terms;
    std::vector<Ray> rays[2];          // shadow, environment
    std::vector<uint8_t> blocked[2];

    static int slot(RayKind kind) { return kind == kShadowRays ? 0 : 1; }
    void clear() {
        entries.clear();
        terms.clear();
        for (int k = 0; k < 2; ++k) rays[k].clear();
    }
    void add(const Vec3f& value, const Ray& ray, RayKind kind) {
        std::vector<Ray>& r = rays[slot(kind)];
        entries.push_back({value, kind, uint32_t(r.size())});
        r.push_back(ray);
    }
    // Traces the run's rays: shadow rays in packets, environment rays one by one.
    void trace(const RayScene& scene, RayTally& tally) {
        for (int k = 0; k < 2; ++k) {
            const std::vector<Ray>& r = rays[k];
            blocked[k].resize(r.size());
            if (r.empty()) continue;
            const RayKind kind = k == 0 ? kShadowRays : kEnvironmentRays;
            const uint64_t t0 = tally.start();
            if (k == 0) {
                scene.occluded_run(r.data(), r.size(), blocked[k].data());
            } else {
                for (size_t i = 0; i < r.size(); ++i) blocked[k][i] = scene.occluded(r[i]);
            }
            tally.stop(kind, r.size(), t0);
        }
    }
    // The direct light of terms [first, first + count): lit, and (with `unshadowed`) unblocked.
    Vec3f sum(uint32_t first, uint32_t count, Vec3f* unshadowed) const {
        Vec3f total(0.0f);
        for (uint32_t t = first; t < first + count; ++t) {
            const LightTerm& term = terms[t];
            if (term.samples == 0) {
                total += term.fixed;
                if (unshadowed) *unshadowed += term.fixed;
                continue;
            }
            Vec3f lit(0.0f), all(0.0f);
            for (uint32_t e = term.first; e < term.first + term.count; ++e) {
                const LightEntry& entry = entries[e];
                all += entry.value;
                if (!blocked[slot(entry.kind)][entry.ray]) lit += entry.value;
            }
            total += lit / term.samples;
            if (unshadowed) *unshadowed += all / term.samples;
        }
        return total;
    }
};

// One sample of emitter `e` by the emitter's own strategy, weighted against the shader's
// (`mis`: the emitter is also found by shader sampling), with its shadow ray.
void sample_emitter(const Emitter& e, bool mis, const ShadingPoint& sp, const SurfaceShader& shader, const Vec3f& wo,
                    const Vec3f& origin, const Vec2f& u, LightBatch& batch) {
    const LightSample ls = e.sample(sp.p, sp.n, u);
    if (ls.weight == Vec3f(0.0f) || ls.wi.dot(sp.ng) <= 0.0f) return;
    Vec3f f = shader.scatter(sp, ls.wi, wo);
    if (f == Vec3f(0.0f)) return;
    if (mis && !ls.delta) f *= power_heuristic(ls.pdf, shader.direction_pdf(sp, wo, ls.wi));
    const float tfar = std::isinf(ls.distance) ? INFINITY : ls.distance * (1.0f - 1e-4f);
    batch.add(f * ls.weight, Ray{origin, ls.wi, tfar, sp.time}, mis ? kEnvironmentRays : kShadowRays);
}

// One sample of the shader's reflection that escapes to emitter `e` (sky, environment).
void sample_shader(const Emitter& e, const ShadingPoint& sp, const SurfaceShader& shader, const Vec3f& wo,
                   const Vec3f& origin, const Vec2f& u, LightBatch& batch) {
    Vec3f wi;
    const float pdf = shader.sample_direction(sp, wo, u, wi);
    if (pdf <= 0.0f || wi.dot(sp.ng) <= 0.0f) return;
    const Vec3f le = e.escaped(wi);
    if (le == Vec3f(0.0f)) return;
    const Vec3f f = shader.scatter(sp, wi, wo);
    if (f == Vec3f(0.0f)) return;
    batch.add(f * le * (power_heuristic(pdf, e.pdf(sp.p, sp.n, wi)) / pdf), Ray{origin, wi, INFINITY, sp.time},
              kEnvironmentRays);
}

// Direct light at a hit, as terms of the batch: each emitter's own number of samples (averaged
// when summed); lights that escaping rays see get as many shader samples beside them (multiple
// importance sampling). The first of the terms it adds.
uint32_t gather_direct_light(const Lighting& L, const ShadingPoint& sp, const SurfaceShader& shader, const Vec3f& wo,
                             const Vec3f& origin, const PixelSampler& ps, uint32_t s, LightBatch& batch) {
    const uint32_t first = uint32_t(batch.terms.size());
    for (size_t k = 0; k < L.emitters.size(); ++k) {
        LightTerm term;
        if (const IrradianceSH* e = L.irradiance_of(k)) {
            term.fixed = shader.albedo(sp) * e->at(sp.n) * float(1.0 / kPi);
            batch.terms.push_back(term);
            continue;
        }
        const Emitter& e = *L.emitters[k];
        const bool mis = e.seen_by_escaping_rays();
        const int own = std::max(1, e.samples);
        const uint32_t n = uint32_t(L.max_light_samples > 0 ? std::min(own, L.max_light_samples) : own);
        const uint32_t pair = PixelSampler::kFirstEmitterPair + 2 * uint32_t(k);
        term.samples = float(n);
        term.first = uint32_t(batch.entries.size());
        for (uint32_t j = 0; j < n; ++j) {
            sample_emitter(e, mis, sp, shader, wo, origin, ps.get_2d(s * n + j, pair), batch);
            if (mis) sample_shader(e, sp, shader, wo, origin, ps.get_2d(s * n + j, pair + 1), batch);
        }
        term.count = uint32_t(batch.entries.size()) - term.first;
        batch.terms.push_back(term);
    }
    return first;
}

// A camera sample shaded but for its shadow rays: what it brings apart from its direct light,
// and where its direct light's terms are in the batch.
struct PendingSample {
    SampleValue value;
    bool lit = false;      // a hit: add its direct light
    bool catcher = false;  // a shadow catcher: its direct light makes alpha and the matte instead
    uint32_t first_term = 0;
};

// Camera sample `s` of the pixel at display raster (x, y) from its ray's first hit, its light
// samples (from the pixel's sampler, made only for a hit) added to the batch; `shaded` (may be
// null) gets the hit's shading point.
PendingSample begin_sample(const Lighting& L, const RayHit& hit, int64_t frame_key, int x, int y, uint32_t s,
                           LightBatch& batch, ShadingPoint* shaded) {
    const Vec3f& d = hit.ray.direction;
    PendingSample pending;
    SampleValue& v = pending.value;
    if (!hit.found()) {
        if (!L.background_visible) return pending;
        for (const Emitter* e : L.emitters)
            if (e->visible_in_background()) v.rgb += e->escaped(d);
        v.alpha = 1.0f;
        return pending;
    }
    ShadingPoint sp = L.scene.shading_point(hit);
    const SurfaceShader& shader = *L.shaders[sp.surface];
    shader.look_up(sp);
    if (shaded) *shaded = sp;
    const Vec3f wo = -d;
    // Offset along the geometric normal, scaled to the hit's magnitude (float precision).
    const float eps = 1e-4f * std::max(1.0f, std::max({std::abs(sp.p.x), std::abs(sp.p.y), std::abs(sp.p.z)}));
    const Vec3f origin = sp.shadow_origin + sp.ng * eps;
    pending.lit = true;
    pending.catcher = shader.shadow_catcher();
    const PixelSampler ps(frame_key, x, y);
    pending.first_term = gather_direct_light(L, sp, shader, wo, origin, ps, s, batch);
    if (pending.catcher) return pending;
    v.rgb = shader.emission(sp, wo);
    v.albedo = shader.albedo(sp);
    v.alpha = 1.0f;
    return pending;
}

// The sample's value once the batch is traced.
SampleValue finish_sample(const PendingSample& pending, const LightBatch& batch, size_t emitters) {
    SampleValue v = pending.value;
    if (!pending.lit) return v;
    if (pending.catcher) {
        // Invisible in RGB; alpha and the matte are the fraction of its light that is blocked.
        Vec3f unshadowed(0.0f);
        const float lit = luminance(batch.sum(pending.first_term, uint32_t(emitters), &unshadowed));
        const float all = luminance(unshadowed);
        v.shadow = all > 0.0f ? std::clamp(1.0f - lit / all, 0.0f, 1.0f) : 0.0f;
        v.alpha = v.shadow;
        return v;
    }
    v.rgb = v.rgb + batch.sum(pending.first_term, uint32_t(emitters), nullptr);
    return v;
}

// The data AOVs of pixel (x, y) from the first hit of the ray through its centre (from the
// frame's own camera at the frame's own time) and its shading point: Z, N, P, partId and motion.
void centre_aovs(const RayScene& scene, const FilmCamera& camera, const IntegratorSettings& settings,
                 const MotionSpan* motion, const RayHit& hit, const ShadingPoint& sp, int x, int y, Film& film) {
    if (!hit.found()) return;
    const size_t i = film.index(x, y);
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

// A tile's pixels, row by row: sums[k] for the tile's k-th pixel in row order.
struct TileSpan {
    int x0, y0, width, height;
    size_t pixels() const { return size_t(width) * size_t(height); }
    int x(size_t k) const { return x0 + int(k % size_t(width)); }
    int y(size_t k) const { return y0 + int(k / size_t(width)); }
};

// What a tile needs besides its pixels.
struct TileJob {
    const Lighting& L;
    const ShutterCamera& camera;
    const IntegratorSettings& settings;
    const MotionSpan* motion;
    int samples;
    float radius;  // of the tent filter, in pixels
    bool blur;     // camera samples get shutter times
    std::optional<Imath::Box2d> reach;  // camera_reach (nullopt: rays may meet the scene anywhere)

    // Whether no camera ray of the tile's pixels can meet the scene.
    bool misses_scene(const TileSpan& tile, const Film& film) const {
        if (!reach) return false;
        const Vec2d lo(tile.x0 + film.x0, tile.y0 + film.y0);
        return !reach->intersects(Imath::Box2d(lo, lo + Vec2d(tile.width, tile.height)));
    }
};

// camera_reach for the tiles, when they may be culled: a still camera and the setting on.
std::optional<Imath::Box2d> tile_reach(const RayScene& scene, const ShutterCamera& camera, float radius, bool cull) {
    if (!cull || camera.steps() > 1) return std::nullopt;
    return camera_reach(scene, camera.at_frame(), radius);
}

// The first hits of `count` rays, in packets or one by one as the settings ask (the same hits).
void trace_run(const RayScene& scene, RayPacking packing, const Ray* rays, size_t count, RayHit* hits) {
    if (packing == RayPacking::Packets8) {
        scene.intersect_run(rays, count, hits);
    } else {
        for (size_t k = 0; k < count; ++k) hits[k] = scene.intersect(rays[k]);
    }
}


// The camera rays of samples [first, first + count) of the tile's (pixel, sample) sequence. The
// sampler is keyed by display raster position, so overscan never changes the pixels inside the
// display window; each pixel's scrambles are drawn once for its run of samples.
void camera_sample_rays(const TileJob& job, const TileSpan& tile, const Film& film, size_t first, size_t count,
                        Ray* rays) {
    const size_t n = size_t(job.samples);
    for (size_t j = 0; j < count;) {
        const size_t k = (first + j) / n;
        const int rx = tile.x(k) + film.x0, ry = tile.y(k) + film.y0;
        const size_t end = std::min(count, (k + 1) * n - first);  // this pixel's last sample in the run, + 1
        if (job.settings.centre_samples) {
            Vec3f o, d;
            job.camera.at_frame().generate_ray(rx + 0.5, ry + 0.5, o, d);
            for (; j < end; ++j) rays[j] = Ray{o, d, INFINITY, job.settings.frame_time};
            continue;
        }
        const PixelSampler ps(job.settings.frame_key, rx, ry);
        const PixelSampler::PairScramble position = ps.scramble(PixelSampler::kPixelPair);
        const PixelSampler::PairScramble shutter = ps.scramble(PixelSampler::kTimePair);
        for (uint32_t s = uint32_t(first + j - k * n); j < end; ++j, ++s) {
            const Vec2f u = PixelSampler::get_2d(s, position);
            // Stratified over the shutter: the time pair's first dimension.
            const float time = job.blur ? PixelSampler::get_2d(s, shutter).x : 0.0f;
            Vec3f o, d;
            job.camera.generate_ray(rx + 0.5 + job.radius * sample_tent(u.x), ry + 0.5 + job.radius * sample_tent(u.y),
                                    time, o, d);
            rays[j] = Ray{o, d, INFINITY, time};
        }
    }
}

// A tile's working buffers: one run of camera samples and their shading.
struct TileRun {
    std::vector<Ray> rays = std::vector<Ray>(kRun);
    std::vector<RayHit> hits = std::vector<RayHit>(kRun);
    std::vector<PendingSample> pending = std::vector<PendingSample>(kRun);
    LightBatch batch;
};

// Camera samples [first, first + count) of the tile made and traced (or, outside the scene's
// reach, given their misses untraced) into run.hits.
void trace_camera_run(const TileJob& job, const TileSpan& tile, const Film& film, size_t first, size_t count,
                      bool outside, TileRun& run, RayTally& tally) {
    const uint64_t t0 = tally.start();
    camera_sample_rays(job, tile, film, first, count, run.rays.data());
    tally.stop(kCameraMaking, count, t0);
    if (outside) {
        for (size_t j = 0; j < count; ++j)
            run.hits[j] = RayHit{RayHit::kNothing, 0, 0, 0, run.rays[j].tfar, Vec3f(0.0f), run.rays[j]};
        tally.count(kCulledRays, count);
        return;
    }
    const uint64_t t1 = tally.start();
    trace_run(job.L.scene, job.settings.camera_packing, run.rays.data(), count, run.hits.data());
    tally.stop(kCameraRays, count, t1);
}

// The run's samples shaded, their shadow rays traced together, each added to its pixel's sum;
// with centre_samples, each pixel's first sample writes the data AOVs.
void shade_run(const TileJob& job, const TileSpan& tile, Film& film, size_t first, size_t count, TileRun& run,
               std::vector<SampleValue>& sums, RayTally& tally) {
    const size_t n = size_t(job.samples);
    run.batch.clear();
    for (size_t j = 0; j < count; ++j) {
        const size_t k = (first + j) / n;
        const uint32_t s = uint32_t((first + j) % n);
        const bool centre = job.settings.centre_samples && s == 0;
        ShadingPoint sp;
        run.pending[j] = begin_sample(job.L, run.hits[j], job.settings.frame_key, tile.x(k) + film.x0, tile.y(k) + film.y0,
                                      s, run.batch, centre ? &sp : nullptr);
        if (centre)
            centre_aovs(job.L.scene, job.camera.at_frame(), job.settings, job.motion, run.hits[j], sp, tile.x(k), tile.y(k),
                        film);
    }
    run.batch.trace(job.L.scene, tally);
    for (size_t j = 0; j < count; ++j) {
        const SampleValue v = finish_sample(run.pending[j], run.batch, job.L.emitters.size());
        SampleValue& sum = sums[(first + j) / n];
        sum.rgb += v.rgb;
        sum.alpha += v.alpha;
        sum.albedo += v.albedo;
        sum.shadow += v.shadow;
    }
}

// The tile's pixels: their sums over `samples` into the film's beauty, albedo and shadow.
void store_pixels(const std::vector<SampleValue>& sums, int samples, const TileSpan& tile, Film& film) {
    const float inv = 1.0f / float(samples);
    for (size_t k = 0; k < sums.size(); ++k) {
        const SampleValue& sum = sums[k];
        const size_t i = film.index(tile.x(k), tile.y(k));
        float* px = &film.rgba[4 * i];
        px[0] = sum.rgb.x * inv;
        px[1] = sum.rgb.y * inv;
        px[2] = sum.rgb.z * inv;
        px[3] = sum.alpha * inv;
        if (!film.albedo.empty())
            for (int c = 0; c < 3; ++c) film.albedo[3 * i + size_t(c)] = sum.albedo[c] * inv;
        if (!film.shadow.empty()) film.shadow[i] = sum.shadow * inv;
    }
}

// The tile's pixel-centre rays, one by one, and the data AOVs of their hits.
void trace_centre_rays(const TileJob& job, const TileSpan& tile, Film& film, TileRun& run, RayTally& tally) {
    const FilmCamera& camera = job.camera.at_frame();
    const RayScene& scene = job.L.scene;
    for (size_t first = 0; first < tile.pixels(); first += kRun) {
        const size_t count = std::min(kRun, tile.pixels() - first);
        const uint64_t t0 = tally.start();
        for (size_t j = 0; j < count; ++j) {
            Vec3f o, d;
            const size_t k = first + j;
            camera.generate_ray(tile.x(k) + film.x0 + 0.5, tile.y(k) + film.y0 + 0.5, o, d);
            run.rays[j] = Ray{o, d, INFINITY, job.settings.frame_time};
        }
        // One by one: packets would round t in the last bits for some hits, and these rays make
        // Z, P and the motion AOV (a tenth of the packets' gain at 16 samples).
        trace_run(scene, RayPacking::Single, run.rays.data(), count, run.hits.data());
        tally.stop(kCentreRays, count, t0);
        for (size_t j = 0; j < count; ++j) {
            if (!run.hits[j].found()) continue;
            centre_aovs(scene, camera, job.settings, job.motion, run.hits[j], scene.shading_point(run.hits[j]),
                        tile.x(first + j), tile.y(first + j), film);
        }
    }
}

// One tile: its camera samples in (pixel, sample) order, pixels row by row, kRun at a time made,
// traced in packets and shaded in that order; then the pixel-centre rays of the data AOVs, one
// by one (with centre_samples, each pixel's first sample gives them as it is shaded).
void render_tile(const TileJob& job, const TileSpan& tile, Film& film, RayTally& tally) {
    const size_t n = size_t(job.samples);
    const size_t total = tile.pixels() * n;
    const bool centred = job.settings.centre_samples;
    const bool outside = job.misses_scene(tile, film);
    if (outside && !job.L.background_visible) {
        // Nothing to meet and nothing behind: the blank film's zeros (and infinite depth) stand.
        tally.count(kCulledRays, total + (centred ? 0 : tile.pixels()));
        return;
    }
    std::vector<SampleValue> sums(tile.pixels());
    TileRun run;
    for (size_t first = 0; first < total; first += kRun) {
        const size_t count = std::min(kRun, total - first);
        trace_camera_run(job, tile, film, first, count, outside, run, tally);
        shade_run(job, tile, film, first, count, run, sums, tally);
    }
    store_pixels(sums, job.samples, tile, film);
    if (centred) return;  // the data AOVs came with the samples
    if (outside) {
        tally.count(kCulledRays, tile.pixels());
        return;  // no data AOVs where nothing is met
    }
    trace_centre_rays(job, tile, film, run, tally);
}

}  // namespace

std::optional<Imath::Box2d> camera_reach(const RayScene& scene, const FilmCamera& camera, float radius) {
    Imath::Box2d r;
    if (!camera.project_box(scene.bounds(), r)) return std::nullopt;
    if (r.isEmpty()) return r;
    const double grow = double(radius) + 1.0;
    return Imath::Box2d(r.min - Vec2d(grow), r.max + Vec2d(grow));
}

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
    const Lighting L{scene, shaders, emitters, background, settings.max_light_samples, settings.emitter_irradiance};
    const bool blur = camera.steps() > 1 || scene.mesh_steps() > 1 || scene.sphere_steps() > 1;
    const float radius = float(0.5 * settings.filter_width_px);
    const TileJob job{L,    camera, settings, motion, std::max(1, settings.samples), radius,
                      blur, tile_reach(scene, camera, radius, settings.cull_outside_scene)};
    RayTally frame;
    std::mutex frame_mutex;
    const Stopwatch wall_clock;
    const uint64_t ticks0 = ticks();
    tbb::parallel_for(
        tbb::blocked_range2d<int>(0, film.height, kTile, 0, film.width, kTile),
        [&](const tbb::blocked_range2d<int>& tile) {
            if (settings.stop && settings.stop->requested()) return;
            RayTally tally;
            tally.timed = settings.time_rays;
            const TileSpan span{tile.cols().begin(), tile.rows().begin(), int(tile.cols().size()), int(tile.rows().size())};
            render_tile(job, span, film, tally);
            const std::lock_guard<std::mutex> lock(frame_mutex);
            for (int k = 0; k < kRayKinds; ++k) {
                frame.rays[k] += tally.rays[k];
                frame.spent[k] += tally.spent[k];
            }
        });
    throw_if_stopped(settings.stop);
    if (!stats) return;
    const double wall = wall_clock.seconds();
    const uint64_t wall_ticks = ticks() - ticks0;
    const double seconds_per_tick = wall_ticks > 0 ? wall / double(wall_ticks) : 0.0;
    RayKindStats* kinds[kRayKinds] = {&stats->camera, &stats->pixel_centre, &stats->shadow, &stats->environment,
                                      &stats->camera_making, &stats->culled};
    stats->rays = 0;
    for (int k = 0; k < kRayKinds; ++k) {
        kinds[k]->rays = frame.rays[k];
        kinds[k]->seconds = double(frame.spent[k]) * seconds_per_tick;
        if (k != kCameraMaking && k != kCulledRays) stats->rays += frame.rays[k];
    }
}

}  // namespace kao
