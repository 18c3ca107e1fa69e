// Surface distance: two rays per point, the nearer hit wins.
#include "render/surface_distance.h"
#include <tbb/parallel_for.h>
#include <cmath>

namespace kao {

namespace {
bool nearest_hit(const RayScene& scene, const Vec3f& o, const Vec3f& d, float tfar, float& t, uint32_t& patch) {
    const RayHit hit = scene.intersect(Ray{o, d, tfar});
    if (!hit.found()) return false;
    patch = scene.mesh().triangle_patch[hit.element];
    t = hit.t;
    return true;
}
}  // namespace

std::vector<char> outer_vertices(const RayDevice& device, const std::vector<Vec3f>& positions,
                                 const std::vector<Vec3f>& normals, const std::vector<uint32_t>& indices) {
    const OcclusionMesh mesh(device, positions, indices);
    Box3d box;
    for (const Vec3f& p : positions) box.extendBy(Vec3d(p.x, p.y, p.z));
    const float offset = 1e-4f * float((box.max - box.min).length());  // off the vertex's own triangles
    std::vector<char> outer(positions.size(), 0);
    tbb::parallel_for(size_t(0), positions.size(), [&](size_t i) {
        if (normals[i].length() == 0) return;
        const Vec3f n = normals[i].normalized(), o = positions[i] + n * offset;
        outer[i] = !mesh.occluded(Ray{o, n});
    });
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
