// Surface distance: how far the points of a reference (e.g. a scanned head) lie from a tessellated
// surface, measured along each point's normal in both directions with Embree, for kao build's
// --reference-mesh figures.
#pragma once
#include "render/ray_scene.h"
#include <vector>

namespace kao {

struct PointDistance {
    float distance = -1;  // -1: no surface within max_distance along the normal
    uint32_t patch = 0;   // the patch that was hit
};

// Which vertices of a triangle mesh lie on its outer skin: the ray from each along its normal
// escapes the mesh. A scan's inner sheets (the pockets behind closed lids, a mouth bag) do not:
// their normal rays meet the lids or the bag's other side.
std::vector<char> outer_vertices(const RayDevice& device, const std::vector<Vec3f>& positions,
                                 const std::vector<Vec3f>& normals, const std::vector<uint32_t>& indices);

// One point: the nearer of the hits along +n and -n; `signed_distance` is +t for a hit along -n
// (the surface lies behind the point) and -t along +n.
PointDistance distance_along_normal(const RayScene& surface, const Vec3f& point, const Vec3f& normal, float max_distance,
                                    float* signed_distance = nullptr);

std::vector<PointDistance> distances_along_normals(const RayScene& surface, const std::vector<Vec3f>& points,
                                                   const std::vector<Vec3f>& normals, float max_distance);

}  // namespace kao
