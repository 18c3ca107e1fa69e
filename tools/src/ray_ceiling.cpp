// The Embree-alone ceiling on a frame's own scene: coherent camera rays (single and packets) and
// incoherent occlusion rays from the mesh (see ray_ceiling.h).
#include "ray_ceiling.h"
#include "render/sampling.h"
#include "base/stopwatch.h"
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <algorithm>
#include <atomic>
#include <random>
#include <vector>

namespace kao {

namespace {

// Rays traced together by one task: whole rows of a 1080p frame, a multiple of 8.
constexpr size_t kBlock = 4096;

// The frame's camera rays through its pixel centres, row by row (kao's own camera at the frame's
// time, as the pixel-centre rays are made), inside `reach` (the rays that may meet the scene: what
// kao traces; the rest it culls without tracing).
std::vector<Ray> camera_rays(const FilmCamera& camera, const Film& film, float time,
                             const std::optional<Imath::Box2d>& reach) {
    std::vector<Ray> rays;
    rays.reserve(film.pixels());
    for (int y = 0; y < film.height; ++y)
        for (int x = 0; x < film.width; ++x) {
            const Vec2d centre(x + film.x0 + 0.5, y + film.y0 + 0.5);
            if (reach && !reach->intersects(centre)) continue;
            Vec3f o, d;
            camera.generate_ray(centre.x, centre.y, o, d);
            rays.push_back(Ray{o, d, INFINITY, time});
        }
    return rays;
}

// `count` rays from random points on the mesh (triangles by area), in cosine-distributed
// directions about the triangle's normal on the side away from its vertex normals (which point
// into the head on kao's faces: measured on the demo face, 9% of these rays are blocked, 93% of
// those toward the vertex normals); offset as the integrator offsets its shadow rays. From a fixed
// seed, at the frame's time.
std::vector<Ray> surface_rays(const TriangleMesh& mesh, size_t count, float time) {
    std::vector<Ray> rays;
    const size_t n = mesh.triangle_count();
    if (n == 0) return rays;
    std::vector<double> area(n);
    auto corner = [&](size_t t, int k) { return mesh.positions[mesh.indices[3 * t + size_t(k)]]; };
    for (size_t t = 0; t < n; ++t) area[t] = (corner(t, 1) - corner(t, 0)).cross(corner(t, 2) - corner(t, 0)).length();
    std::discrete_distribution<size_t> pick(area.begin(), area.end());
    std::mt19937_64 rng(14);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    rays.reserve(count);
    while (rays.size() < count) {
        const size_t t = pick(rng);
        float b1 = unit(rng), b2 = unit(rng);
        if (b1 + b2 > 1.0f) b1 = 1.0f - b1, b2 = 1.0f - b2;
        const Vec3f p = corner(t, 0) * (1.0f - b1 - b2) + corner(t, 1) * b1 + corner(t, 2) * b2;
        Vec3f ng = (corner(t, 1) - corner(t, 0)).cross(corner(t, 2) - corner(t, 0));
        if (ng.length() == 0.0f) continue;
        const uint32_t* idx = &mesh.indices[3 * t];
        const Vec3f vn = mesh.normals[idx[0]] + mesh.normals[idx[1]] + mesh.normals[idx[2]];
        ng = ng.normalized() * (ng.dot(vn) < 0.0f ? 1.0f : -1.0f);  // away from the vertex normals
        const float eps = 1e-4f * std::max(1.0f, std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}));
        rays.push_back(Ray{p + ng * eps, cosine_hemisphere(Vec2f(unit(rng), unit(rng)), ng), INFINITY, time});
    }
    return rays;
}

// Rays per second of tracing over every thread, and the fraction `trace` (a block of rays -> how
// many met something) reports.
template <class Trace>
std::pair<double, double> throughput(const std::vector<Ray>& rays, int threads, const Trace& trace) {
    std::atomic<int64_t> nanoseconds{0};
    std::atomic<size_t> met{0};
    const size_t blocks = (rays.size() + kBlock - 1) / kBlock;
    tbb::parallel_for(tbb::blocked_range<size_t>(0, blocks), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t b = r.begin(); b < r.end(); ++b) {
            const size_t first = b * kBlock, count = std::min(kBlock, rays.size() - first);
            const Stopwatch clock;
            const size_t m = trace(rays.data() + first, count);
            nanoseconds += clock.nanoseconds();
            met += m;
        }
    });
    const double seconds = double(nanoseconds.load()) * 1e-9;
    return {seconds > 0 ? double(rays.size()) * threads / seconds : 0.0, double(met) / double(std::max<size_t>(1, rays.size()))};
}

}  // namespace

RayCeiling measure_ray_ceiling(const RayScene& scene, const FilmCamera& camera, const Film& film, float frame_time,
                               int passes) {
    RayCeiling c;
    c.passes = passes;
    c.threads = tbb::this_task_arena::max_concurrency();
    const std::vector<Ray> coherent = camera_rays(camera, film, frame_time, camera_reach(scene, camera, 0.0f));
    const std::vector<Ray> incoherent = surface_rays(scene.mesh(), film.pixels(), frame_time);
    c.coherent_rays = coherent.size();
    c.incoherent_rays = incoherent.size();
    auto hits = [&](RayPacking p) { return [&scene, p](const Ray* r, size_t n) { return scene.count_hits(r, n, p); }; };
    auto blocked = [&](RayPacking p) { return [&scene, p](const Ray* r, size_t n) { return scene.count_occluded(r, n, p); }; };
    // Interleaved passes, the best of each kept: the machine is shared, and the best pass is the
    // one least disturbed.
    for (int pass = 0; pass < passes; ++pass) {
        const auto single = throughput(coherent, c.threads, hits(RayPacking::Single));
        const auto packets = throughput(coherent, c.threads, hits(RayPacking::Packets8));
        const auto scattered = throughput(incoherent, c.threads, blocked(RayPacking::Single));
        const auto scattered8 = throughput(incoherent, c.threads, blocked(RayPacking::Packets8));
        c.coherent_single_rays_per_second = std::max(c.coherent_single_rays_per_second, single.first);
        c.coherent_rays_per_second = std::max(c.coherent_rays_per_second, packets.first);
        c.incoherent_rays_per_second = std::max(c.incoherent_rays_per_second, scattered.first);
        c.incoherent_packet_rays_per_second = std::max(c.incoherent_packet_rays_per_second, scattered8.first);
        c.coherent_hit_fraction = packets.second;
        c.incoherent_blocked_fraction = scattered.second;
    }
    return c;
}

}  // namespace kao
