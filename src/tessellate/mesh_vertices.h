// MeshVertices: a mesh's vertices evaluated on another patch network of the same topology (the
// shot at another time within the shutter). The mesh is diced once per frame; every vertex
// remembers the patch and (u, w) it came from (TriangleMesh::vertex_patch, vertex_uw), so the
// same samples land on the moved surface, and the triangles, their (u, w) corners and the
// tessellation's crack-freedom stay those of the frame's own dicing.
#pragma once
#include "surface/patch_network.h"
#include "tessellate/triangle_mesh.h"
#include <vector>

namespace kao {

// Positions and unit normals, one per mesh vertex, in the mesh's vertex order.
struct MeshVertices {
    std::vector<Vec3f> positions;
    std::vector<Vec3f> normals;
};

// The mesh's vertices on `network`: each at its own patch and (u, w). Throws std::invalid_argument
// when a vertex names a patch the network does not have (not the same topology).
MeshVertices vertices_on(const TriangleMesh& mesh, const PatchNetwork& network);
// The same on patches indexed like the network's (the reference patches of Pref).
MeshVertices vertices_on(const TriangleMesh& mesh, const std::vector<BiquarticPatch>& patches);

}  // namespace kao
