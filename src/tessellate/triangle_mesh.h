// TriangleMesh: the tessellation of a patch network for one frame. Positions and normals are
// evaluated on the patches (not faceted); every triangle knows its patch and the (u, w) of its
// three corners on that patch, for texture projection and for re-evaluating motion steps.
#pragma once
#include "base/math.h"
#include <cstdint>
#include <vector>

namespace kao {

struct TriangleMesh {
    std::vector<Vec3f> positions;
    std::vector<Vec3f> normals;
    std::vector<uint32_t> indices;        // 3 per triangle
    std::vector<uint32_t> triangle_patch; // 1 per triangle
    std::vector<Vec2f> corner_uw;         // 3 per triangle: (u, w) of each corner on its patch
    // Triangles t with quad_start[t] != 0 begin a quad of the inner grid with t + 1: t is
    // (a, b, c) and t + 1 is (a, c, d) over the cell a-b-c-d. The ray tracer stores such pairs as
    // one quad (half the primitives to build and traverse).
    std::vector<uint8_t> quad_start;      // 1 per triangle

    size_t triangle_count() const { return triangle_patch.size(); }
};

}  // namespace kao
