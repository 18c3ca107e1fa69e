// A reference head (a scan, a model's identity) as kao traces it: its triangles as a mesh to
// trace (one patch, no (u, w)), and the check that a mesh given as a face's reference is a head
// like that face at all, before any figure is measured against it (kao build --reference-mesh,
// tools/bench --likeness).
#pragma once
#include "base/math.h"
#include "render/ray_scene.h"
#include "tessellate/triangle_mesh.h"
#include <string>
#include <vector>

namespace kao {

// A triangle mesh (world positions, unit normals, 3 indices a triangle) as a RayScene's mesh.
TriangleMesh traced_triangles(const std::vector<Vec3f>& positions, const std::vector<Vec3f>& normals,
                              const std::vector<uint32_t>& indices);

// The share of the face's feature points that must find the reference nearby.
constexpr double kReferenceHeadPointShare = 0.8;
// How near, along the skin's normal at the point, in face widths.
constexpr double kReferenceHeadReach = 0.1;

// Throws InputError naming `path` unless the mesh has triangles and, for at least
// kReferenceHeadPointShare of the face's feature points (`points` on the built skin, `normals`
// the skin's there), lies within kReferenceHeadReach face widths of the point along its normal:
// a cube, a prop or a head placed elsewhere is not a reference for this face.
void require_reference_head(const std::string& path, const RayScene& reference, const std::vector<Vec3f>& points,
                            const std::vector<Vec3f>& normals, double face_width);

}  // namespace kao
