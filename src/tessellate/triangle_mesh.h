// TriangleMesh: the tessellation of a patch network for one frame. Positions and normals are
// evaluated on the patches (not faceted). Every vertex knows the patch and (u, w) it was evaluated
// at (a vertex on a shared border: its owner side), so motion steps re-evaluate the same samples
// on a moved network; every triangle knows its patch and its corners' (u, w) on that patch, for
// texture projection.
#pragma once
#include "base/math.h"
#include <cstdint>
#include <vector>

namespace kao {

struct TriangleMesh {
    std::vector<Vec3f> positions;
    std::vector<Vec3f> normals;
    std::vector<uint32_t> vertex_patch;   // 1 per vertex
    std::vector<Vec2f> vertex_uw;         // 1 per vertex
    std::vector<uint32_t> indices;        // 3 per triangle
    std::vector<uint32_t> triangle_patch; // 1 per triangle
    std::vector<Vec2f> corner_uw;         // 3 per triangle: (u, w) of each corner on its patch
    // Triangles t with quad_start[t] != 0 begin a quad of the inner grid with t + 1: t is
    // (a, b, c) and t + 1 is (a, c, d) over the cell a-b-c-d. The ray tracer stores such pairs as
    // one quad (half the primitives to build and traverse).
    std::vector<uint8_t> quad_start;      // 1 per triangle
    // Each patch's inner grid: (nu - 1) x (nw - 1) vertices from first_vertex, u fastest, at
    // (i / nu, j / nw) for i, j from 1, so another time's network can evaluate them a row at a
    // time (vertices_on) as the dicing did.
    struct InnerGrid {
        uint32_t patch, first_vertex;
        int nu, nw;
    };
    std::vector<InnerGrid> inner_grids;   // 1 per patch

    size_t triangle_count() const { return triangle_patch.size(); }
};

}  // namespace kao
