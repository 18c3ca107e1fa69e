// Loading a textured triangle mesh (a head scan, a prop) from glTF 2.0 (.gltf or .glb) with
// tinygltf: the default scene's triangle primitives in world space, with normals and TEXCOORD_0,
// and on request each primitive's material (pbrMetallicRoughness factors and the base-colour
// texture's encoded image, embedded or external).
#pragma once
#include "base/math.h"
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kao {

// An image as the file gives it, still encoded (PNG, JPEG, ...): decoding is the caller's.
struct GltfImage {
    std::string where;      // its JSON pointer in the glTF, "/images/3"
    std::string file;       // an external image's path (resolved), "" when embedded
    std::string mime_type;  // as declared ("" when not), e.g. "image/png"
    std::shared_ptr<const std::vector<unsigned char>> bytes;
};

// glTF sampler settings (OpenGL enums, glTF 2.0 5.26).
constexpr int kGltfRepeat = 10497, kGltfClampToEdge = 33071, kGltfMirroredRepeat = 33648;
constexpr int kGltfNearest = 9728, kGltfLinear = 9729;

// A base-colour texture: its image and how it is sampled.
struct GltfTexture {
    std::string where;  // the textureInfo's pointer, ".../pbrMetallicRoughness/baseColorTexture"
    GltfImage image;
    int wrap_s = kGltfRepeat, wrap_t = kGltfRepeat;
    int mag_filter = kGltfLinear;  // kGltfNearest or kGltfLinear (unset: linear)
};

// A primitive's material: the core metallic-roughness factors (glTF's defaults where absent).
struct GltfMaterial {
    int index = -1;     // in the file's materials; -1: primitives without a material
    std::string name;   // the file's, may be empty
    std::string where;  // "/materials/2" ("" for index -1)
    std::array<double, 4> base_color_factor{1, 1, 1, 1};  // linear RGBA
    double metallic = 1.0, roughness = 1.0;
    std::optional<GltfTexture> base_color_texture;  // read from TEXCOORD_0
};

// What load_gltf_mesh reads besides the geometry, and where it puts the scene.
struct GltfOptions {
    // Applied after the node hierarchy: world = node chain (innermost first), then `placement`.
    Mat4d placement;
    // Read the materials of the primitives (and keep their base-colour images' bytes); without
    // it the images are not even loaded.
    bool materials = false;
};

// A triangle mesh in world space with one texture coordinate set.
struct TexturedMesh {
    std::vector<Vec3f> positions;  // world space
    std::vector<Vec3f> normals;    // world space, unit length; 1 per vertex
    // TEXCOORD_0 (u, v) exactly as stored in the file, 1 per vertex; empty if no primitive has it.
    std::vector<Vec2f> texcoords;
    std::vector<uint32_t> indices;  // 3 per triangle, counter-clockwise seen from the front
    // With GltfOptions::materials: the materials the triangles use, in order of first use, and
    // per triangle its index in them.
    std::vector<GltfMaterial> materials;
    std::vector<uint32_t> triangle_material;

    size_t vertex_count() const { return positions.size(); }
    size_t triangle_count() const { return indices.size() / 3; }
    Imath::Box3f bounds() const {
        Imath::Box3f b;
        for (const Vec3f& p : positions) b.extendBy(p);
        return b;
    }
};

// Loads every primitive of the meshes that the default scene instances (scene 0 if none is marked;
// without scenes, every root node), node transforms and then `options.placement` applied; indices
// of any component type (or none); normals computed (area-weighted) where a primitive has none; a
// transform that mirrors keeps the triangles counter-clockwise. Throws InputError(path, JSON
// pointer, what) for an unreadable, empty or truncated file, no meshes, a primitive without
// POSITION or not made of TRIANGLES, a missing buffer or one too short for its accessors,
// TEXCOORD_0 on some primitives only, or an extension the file requires that kao does not
// support; with materials, also for a missing texture image, a dangling texture, image or
// sampler index, or a base-colour texture on another set than TEXCOORD_0.
TexturedMesh load_gltf_mesh(const std::string& path, const GltfOptions& options = {});

// Area-weighted unit vertex normals (+Z where a vertex has no area) of the triangles from index
// `first_index` over the vertices from `first_vertex` (`normals` already sized like `positions`).
void compute_normals(TexturedMesh& mesh, size_t first_vertex = 0, size_t first_index = 0);

}  // namespace kao
