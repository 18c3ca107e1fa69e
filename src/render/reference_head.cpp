// The reference head's traced mesh and the check that it is a head like the face.
#include "render/reference_head.h"
#include "base/error.h"
#include "render/surface_distance.h"
#include <cstdio>

namespace kao {

TriangleMesh traced_triangles(const std::vector<Vec3f>& positions, const std::vector<Vec3f>& normals,
                              const std::vector<uint32_t>& indices) {
    TriangleMesh t;
    t.positions = positions;
    t.normals = normals;
    t.indices = indices;
    const size_t vertices = positions.size(), triangles = indices.size() / 3;
    t.vertex_patch.assign(vertices, 0);
    t.vertex_uw.assign(vertices, Vec2f(0.0f));
    t.triangle_patch.assign(triangles, 0);
    t.quad_start.assign(triangles, 0);
    t.corner_uw.assign(indices.size(), Vec2f(0.0f));
    return t;
}

void require_reference_head(const std::string& path, const RayScene& reference, const std::vector<Vec3f>& points,
                            const std::vector<Vec3f>& normals, double face_width) {
    if (reference.mesh().triangle_count() == 0)
        throw InputError(path, "", "expected a head mesh, found no triangles");
    const float reach = float(kReferenceHeadReach * face_width);
    size_t near = 0;
    for (size_t k = 0; k < points.size(); ++k) near += distance_along_normal(reference, points[k], normals[k], reach).distance >= 0;
    if (double(near) >= kReferenceHeadPointShare * double(points.size())) return;
    char what[256];
    std::snprintf(what, sizeof what,
                  "expected a head in the face's place: the mesh lies within %.2f face widths of only %zu of the "
                  "face's %zu feature points (at least %.0f%% needed)",
                  kReferenceHeadReach, near, points.size(), 100 * kReferenceHeadPointShare);
    throw InputError(path, "", what);
}

}  // namespace kao
