// Loading a textured triangle mesh (e.g. a head scan) from glTF 2.0 (.gltf or .glb) with tinygltf:
// the default scene's triangle primitives in world space, with normals and TEXCOORD_0.
#pragma once
#include "base/math.h"
#include <cstdint>
#include <string>
#include <vector>

namespace kao {

// A triangle mesh in world space with one texture coordinate set.
struct TexturedMesh {
    std::vector<Vec3f> positions;  // world space
    std::vector<Vec3f> normals;    // world space, unit length; 1 per vertex
    // TEXCOORD_0 (u, v) exactly as stored in the file, 1 per vertex; empty if no primitive has it.
    std::vector<Vec2f> texcoords;
    std::vector<uint32_t> indices;  // 3 per triangle, counter-clockwise seen from the front

    size_t vertex_count() const { return positions.size(); }
    size_t triangle_count() const { return indices.size() / 3; }
    Imath::Box3f bounds() const {
        Imath::Box3f b;
        for (const Vec3f& p : positions) b.extendBy(p);
        return b;
    }
};

// Loads every primitive of the meshes that the default scene instances (scene 0 if none is marked;
// without scenes, every root node), node transforms applied; indices of any component type (or
// none); normals computed (area-weighted) where a primitive has none; a transform that mirrors
// keeps the triangles counter-clockwise. Throws InputError(path, JSON pointer, what) for an
// unreadable, empty or truncated file, no meshes, a primitive without POSITION or not made of
// TRIANGLES, a missing buffer or one too short for its accessors, TEXCOORD_0 on some primitives
// only, or an extension the file requires that kao does not support.
TexturedMesh load_gltf_mesh(const std::string& path);

}  // namespace kao
