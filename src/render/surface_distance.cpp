// Surface distance: two rays per point, the nearer hit wins.
#include "render/surface_distance.h"
#include <tbb/parallel_for.h>
#include <cmath>
#include <limits>

namespace kao {

namespace {
bool nearest_hit(const RayScene& scene, const Vec3f& o, const Vec3f& d, float tfar, float& t, uint32_t& patch) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh{};
    rh.ray.org_x = o.x; rh.ray.org_y = o.y; rh.ray.org_z = o.z;
    rh.ray.dir_x = d.x; rh.ray.dir_y = d.y; rh.ray.dir_z = d.z;
    rh.ray.tnear = 0;
    rh.ray.tfar = tfar;
    rh.ray.mask = ~0u;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene.get(), &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    float b1, b2;
    patch = scene.mesh().triangle_patch[scene.triangle_of_hit(rh.hit.primID, rh.hit.u, rh.hit.v, b1, b2)];
    t = rh.ray.tfar;
    return true;
}
}  // namespace

std::vector<char> outer_vertices(const RayDevice& device, const std::vector<Vec3f>& positions,
                                 const std::vector<Vec3f>& normals, const std::vector<uint32_t>& indices) {
    RTCScene scene = rtcNewScene(device.get());
    RTCGeometry g = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, positions.data(), 0, sizeof(Vec3f),
                               positions.size());
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, indices.data(), 0, 3 * sizeof(uint32_t),
                               indices.size() / 3);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene);
    Box3d box;
    for (const Vec3f& p : positions) box.extendBy(Vec3d(p.x, p.y, p.z));
    const float offset = 1e-4f * float((box.max - box.min).length());  // off the vertex's own triangles
    std::vector<char> outer(positions.size(), 0);
    tbb::parallel_for(size_t(0), positions.size(), [&](size_t i) {
        if (normals[i].length() == 0) return;
        const Vec3f n = normals[i].normalized(), o = positions[i] + n * offset;
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        RTCRay ray{};
        ray.org_x = o.x; ray.org_y = o.y; ray.org_z = o.z;
        ray.dir_x = n.x; ray.dir_y = n.y; ray.dir_z = n.z;
        ray.tnear = 0;
        ray.tfar = std::numeric_limits<float>::infinity();
        ray.mask = ~0u;
        rtcOccluded1(scene, &ctx, &ray);
        outer[i] = ray.tfar >= 0;  // Embree sets tfar to -inf when the ray is blocked
    });
    rtcReleaseScene(scene);
    return outer;
}

PointDistance distance_along_normal(const RayScene& scene, const Vec3f& point, const Vec3f& normal, float max_distance,
                                    float* signed_distance) {
    const Vec3f n = normal.length() > 0 ? normal.normalized() : Vec3f(0, 0, 1);
    float t;
    uint32_t patch;
    PointDistance best;
    for (float sign : {1.0f, -1.0f})
        if (nearest_hit(scene, point, n * sign, max_distance, t, patch) && (best.distance < 0 || t < best.distance)) {
            best = {t, patch};
            if (signed_distance) *signed_distance = -sign * t;
        }
    return best;
}

std::vector<PointDistance> distances_along_normals(const RayScene& scene, const std::vector<Vec3f>& points,
                                                   const std::vector<Vec3f>& normals, float max_distance) {
    std::vector<PointDistance> out(points.size());
    tbb::parallel_for(size_t(0), points.size(),
                      [&](size_t i) { out[i] = distance_along_normal(scene, points[i], normals[i], max_distance); });
    return out;
}

}  // namespace kao
