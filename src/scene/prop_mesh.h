// PropMesh: a static triangle mesh in world space (a prop or reference mesh from glTF), with
// shading normals, texture coordinates and a material per triangle. Props never deform: the
// renderer traces them as they are at every time of the shutter.
#pragma once
#include "base/math.h"
#include <cstdint>
#include <vector>

namespace kao {

struct Shot;

struct PropMesh {
    std::vector<Vec3f> positions;  // world space
    std::vector<Vec3f> normals;    // world space, unit; 1 per vertex
    std::vector<Vec2f> texcoords;  // TEXCOORD_0 as the file stores it (v down the image); empty: none
    std::vector<uint32_t> indices;  // 3 per triangle
    // Per triangle: in a Prop, its index in Prop::materials; in the frame's combined mesh
    // (combined_prop_mesh), its shading slot.
    std::vector<uint32_t> triangle_material;

    size_t triangle_count() const { return indices.size() / 3; }
};

// Every prop of the shot in one mesh, each triangle tagged with its shading slot (prop_slot);
// empty when the shot has no props.
PropMesh combined_prop_mesh(const Shot& shot);

}  // namespace kao
