// Integrator: emission + direct light + occluded sky, per pixel, per sample.
#include "render/integrator.h"
#include "render/sampler.h"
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

Vec3f cosine_hemisphere(const Vec2f& u, const Vec3f& n) {
    const float r = std::sqrt(u.x), phi = 2.0f * float(kPi) * u.y;
    const float x = r * std::cos(phi), y = r * std::sin(phi), z = std::sqrt(std::max(0.0f, 1.0f - u.x));
    const Vec3f t = std::abs(n.x) > 0.5f ? Vec3f(0, 1, 0).cross(n).normalized() : Vec3f(1, 0, 0).cross(n).normalized();
    const Vec3f b = n.cross(t);
    return t * x + b * y + n * z;
}

RTCRayHit make_ray(const Vec3f& o, const Vec3f& d, float tnear, float tfar) {
    RTCRayHit rh;
    rh.ray.org_x = o.x; rh.ray.org_y = o.y; rh.ray.org_z = o.z;
    rh.ray.dir_x = d.x; rh.ray.dir_y = d.y; rh.ray.dir_z = d.z;
    rh.ray.tnear = tnear; rh.ray.tfar = tfar;
    rh.ray.mask = 0xffffffffu; rh.ray.flags = 0; rh.ray.time = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    return rh;
}

bool occluded(RTCScene scene, const Vec3f& o, const Vec3f& d, float tfar) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay r = make_ray(o, d, 0.0f, tfar).ray;
    rtcOccluded1(scene, &ctx, &r);
    return r.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

// The shading context of a hit, normals turned toward the viewer.
// A sphere hit: its normal, and in uw its own coordinates: the angle from its gaze axis (radians)
// and the azimuth around it.
ShadingPoint sphere_point(const RayScene& scene, const RTCRayHit& rh) {
    const RaySphere& s = scene.spheres()[rh.hit.primID];
    ShadingPoint sp;
    const Vec3f o(rh.ray.org_x, rh.ray.org_y, rh.ray.org_z), d(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z);
    sp.p = o + d * rh.ray.tfar;
    sp.n = sp.ng = (sp.p - s.center).normalized();
    const float c = std::clamp(sp.n.dot(s.forward), -1.0f, 1.0f);
    const Vec3f side = (s.forward.cross(Vec3f(0, 1, 0))).normalized();
    sp.uw = Vec2f(std::acos(c), std::atan2(sp.n.dot(s.forward.cross(side)), sp.n.dot(side)));
    sp.patch = UINT32_MAX;
    sp.surface = s.slot;
    sp.pref = sp.p;
    sp.nref = sp.n;
    if (sp.ng.dot(d) > 0) sp.ng = -sp.ng;
    return sp;
}

ShadingPoint shading_point(const RayScene& scene, const RTCRayHit& rh) {
    if (rh.hit.geomID == RayScene::kSphereGeometry) return sphere_point(scene, rh);
    const TriangleMesh& m = scene.mesh();
    float b1, b2;
    const uint32_t t = scene.triangle_of_hit(rh.hit.primID, rh.hit.u, rh.hit.v, b1, b2);
    const float b0 = 1.0f - b1 - b2;
    const uint32_t* idx = &m.indices[3 * size_t(t)];
    ShadingPoint sp;
    const Vec3f o(rh.ray.org_x, rh.ray.org_y, rh.ray.org_z), d(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z);
    sp.p = o + d * rh.ray.tfar;
    sp.ng = Vec3f(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z).normalized();
    sp.n = (m.normals[idx[0]] * b0 + m.normals[idx[1]] * b1 + m.normals[idx[2]] * b2).normalized();
    const Vec2f* uw = &m.corner_uw[3 * size_t(t)];
    sp.uw = uw[0] * b0 + uw[1] * b1 + uw[2] * b2;
    sp.patch = m.triangle_patch[t];
    sp.surface = scene.surface_of_patch(sp.patch);
    if (sp.ng.dot(d) > 0) sp.ng = -sp.ng;
    const bool flipped = sp.n.dot(sp.ng) < 0;
    if (flipped) sp.n = -sp.n;
    sp.pref = sp.p;
    sp.nref = sp.n;
    if (const BiquarticPatch* ref = scene.reference_patch(sp.patch)) {
        sp.pref = to_float(ref->evaluate(sp.uw.x, sp.uw.y));
        const Vec3f nr = to_float(ref->normal(sp.uw.x, sp.uw.y));
        sp.nref = flipped ? -nr : nr;
    }
    return sp;
}

struct Radiance {
    Vec3f rgb{0, 0, 0};
    float alpha = 0;
};

struct Lighting {
    const RayScene& scene;
    const std::vector<const SurfaceShader*>& shaders;
    Vec3f light_dir, light_rgb, sky_rgb;
    bool sky_visible;
};

Radiance shade_sample(const Lighting& L, const Vec3f& o, const Vec3f& d, const PixelSampler& ps,
                      uint32_t s, uint64_t& rays) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh = make_ray(o, d, 0.0f, INFINITY);
    rtcIntersect1(L.scene.get(), &ctx, &rh);
    ++rays;
    Radiance r;
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
        if (L.sky_visible) r = {L.sky_rgb, 1.0f};
        return r;
    }
    const ShadingPoint sp = shading_point(L.scene, rh);
    const SurfaceShader& shader = *L.shaders[sp.surface];
    const Vec3f wo = -d;
    // Offset along the geometric normal, scaled to the hit's magnitude (float precision).
    const float eps = 1e-4f * std::max(1.0f, std::max({std::abs(sp.p.x), std::abs(sp.p.y), std::abs(sp.p.z)}));
    const Vec3f origin = sp.p + sp.ng * eps;
    r.rgb += shader.emission(sp, wo);
    const float cos_l = sp.n.dot(L.light_dir);
    if (cos_l > 0 && sp.ng.dot(L.light_dir) > 0) {
        ++rays;
        if (!occluded(L.scene.get(), origin, L.light_dir, INFINITY))
            r.rgb += shader.evaluate(sp, L.light_dir, wo) * L.light_rgb * cos_l;
    }
    const Vec3f wi = cosine_hemisphere(ps.get_2d(s, 2), sp.n);
    if (wi.dot(sp.ng) > 0) {
        ++rays;
        // Cosine-distributed: f * cos / pdf = f * pi.
        if (!occluded(L.scene.get(), origin, wi, INFINITY))
            r.rgb += shader.evaluate(sp, wi, wo) * L.sky_rgb * float(kPi);
    }
    r.alpha = 1.0f;
    return r;
}

}  // namespace

Film render_image(const RayScene& scene, const FilmCamera& camera, const Format& format,
                  const std::vector<const SurfaceShader*>& shaders, const DistantLight& light,
                  const Sky& sky, const IntegratorSettings& settings, RenderStats* stats) {
    Film film(format.width, format.height);
    const Lighting L{scene, shaders, to_float(light.direction.normalized()),
                     to_float(light.color * light.intensity), to_float(sky.color * sky.intensity), sky.visible};
    std::atomic<uint64_t> total_rays{0};
    const float radius = float(0.5 * settings.filter_width_px);
    const int n = std::max(1, settings.samples);
    tbb::parallel_for(
        tbb::blocked_range2d<int>(0, format.height, kTile, 0, format.width, kTile),
        [&](const tbb::blocked_range2d<int>& tile) {
            uint64_t rays = 0;
            for (int y = tile.rows().begin(); y < tile.rows().end(); ++y) {
                for (int x = tile.cols().begin(); x < tile.cols().end(); ++x) {
                    const PixelSampler ps(settings.frame_key, x, y);
                    Vec3f sum(0.0f);
                    float alpha = 0.0f;
                    for (int s = 0; s < n; ++s) {
                        const Vec2f u = ps.get_2d(uint32_t(s), 0);
                        Vec3f o, d;
                        camera.generate_ray(x + 0.5 + radius * sample_tent(u.x), y + 0.5 + radius * sample_tent(u.y), o, d);
                        const Radiance r = shade_sample(L, o, d, ps, uint32_t(s), rays);
                        sum += r.rgb;
                        alpha += r.alpha;
                    }
                    float* px = &film.rgba[4 * film.index(x, y)];
                    px[0] = sum.x / n;
                    px[1] = sum.y / n;
                    px[2] = sum.z / n;
                    px[3] = alpha / n;
                    // Z: the depth through the pixel centre, unfiltered.
                    Vec3f o, d;
                    camera.generate_ray(x + 0.5, y + 0.5, o, d);
                    RTCIntersectContext ctx;
                    rtcInitIntersectContext(&ctx);
                    RTCRayHit rh = make_ray(o, d, 0.0f, INFINITY);
                    rtcIntersect1(scene.get(), &ctx, &rh);
                    ++rays;
                    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID)
                        film.depth[film.index(x, y)] = float(camera.view_depth(Vec3d(o + d * rh.ray.tfar)));
                }
            }
            total_rays += rays;
        });
    if (stats) stats->rays = total_rays;
    return film;
}

}  // namespace kao
