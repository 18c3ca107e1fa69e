// glTF 2.0 / GLB mesh loading: io/gltf_model parses the file and reads the accessors (checked);
// this file walks the default scene's nodes, checks every index it follows and gathers each
// triangle primitive into one world-space mesh, with its material on request.
#include "io/gltf_mesh.h"
#include "io/gltf_model.h"
#include <Imath/ImathQuat.h>
#include <algorithm>
#include <filesystem>

namespace kao {

namespace {

namespace tg = tinygltf;

// ---------------------------------------------------------------------------------------------
// The extensions the file requires, and the primitives' indices

// Extensions kao can ignore or handles: material extensions (kao renders the core
// metallic-roughness approximation without them) and quantized attributes (any component type is
// read, normalized or not).
void check_required_extensions(const GltfFile& src) {
    const std::vector<std::string>& required = src.model.extensionsRequired;
    for (size_t i = 0; i < required.size(); ++i) {
        const std::string& e = required[i];
        if (e == "KHR_mesh_quantization" || e.rfind("KHR_materials_", 0) == 0) continue;
        src.fail(gltf_pointer("extensionsRequired", i),
                 "the file requires the extension \"" + e + "\", which kao does not support");
    }
}

// Triangle indices, each checked against the vertex count; 0, 1, 2, ... without an accessor.
std::vector<uint32_t> read_indices(const GltfFile& src, const tg::Primitive& prim, const std::string& where,
                                   size_t vertices) {
    std::vector<uint32_t> out;
    if (prim.indices < 0) {
        for (size_t i = 0; i < vertices; ++i) out.push_back(uint32_t(i));
    } else {
        const int type = src.accessor(prim.indices, where + "/indices").componentType;
        if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            src.fail(gltf_pointer("accessors", size_t(prim.indices)) + "/componentType",
                     "expected an unsigned integer type for indices, got " + std::to_string(type));
        for (double v : src.read(prim.indices, where + "/indices", 1)) {
            if (v >= double(vertices))
                src.fail(gltf_pointer("accessors", size_t(prim.indices)),
                     "index " + std::to_string(uint64_t(v)) + " is not below the vertex count " + std::to_string(vertices));
            out.push_back(uint32_t(v));
        }
    }
    if (out.size() % 3 != 0)
        src.fail(where, std::to_string(out.size()) + " indices: expected a multiple of 3 (TRIANGLES)");
    return out;
}

// ---------------------------------------------------------------------------------------------
// Nodes and transforms (Imath row vectors: p * M)

Mat4d local_matrix(const tg::Node& n) {
    Mat4d m;  // identity
    if (n.matrix.size() == 16) {
        // glTF stores column-major for column vectors, which read row by row is Imath's p * M.
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) m[i][j] = n.matrix[size_t(4 * i + j)];
        return m;
    }
    Mat4d s, r, t;
    if (n.scale.size() == 3) s.setScale(Vec3d(n.scale[0], n.scale[1], n.scale[2]));
    if (n.rotation.size() == 4)  // glTF (x, y, z, w)
        r = Imath::Quatd(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]).normalized().toMatrix44();
    if (n.translation.size() == 3) t.setTranslation(Vec3d(n.translation[0], n.translation[1], n.translation[2]));
    return s * r * t;  // scale, then rotate, then translate
}

struct Instance {
    int mesh;
    Mat4d world;
};

void collect_instances(const GltfFile& src, int node, const Mat4d& parent, size_t depth,
                       const std::string& used_at, std::vector<Instance>& out) {
    const auto& nodes = src.model.nodes;
    if (node < 0 || size_t(node) >= nodes.size())
        src.fail(used_at, "node " + std::to_string(node) + " does not exist (the file has " +
                              std::to_string(nodes.size()) + ")");
    const std::string where = gltf_pointer("nodes", size_t(node));
    if (depth > nodes.size()) src.fail(where, "the node hierarchy has a cycle");
    const tg::Node& n = nodes[size_t(node)];
    const Mat4d world = local_matrix(n) * parent;
    if (n.mesh >= 0) {
        if (size_t(n.mesh) >= src.model.meshes.size())
            src.fail(where + "/mesh", "mesh " + std::to_string(n.mesh) + " does not exist");
        out.push_back({n.mesh, world});
    }
    for (size_t c = 0; c < n.children.size(); ++c)
        collect_instances(src, n.children[c], world, depth + 1, where + "/children/" + std::to_string(c), out);
}

// The default scene's root nodes (scene 0 if none is marked); without scenes, every node that is
// no other node's child.
std::vector<int> root_nodes(const GltfFile& src, std::string& used_at) {
    const tg::Model& m = src.model;
    if (!m.scenes.empty()) {
        const int scene = m.defaultScene >= 0 ? m.defaultScene : 0;
        if (size_t(scene) >= m.scenes.size()) src.fail("/scene", "scene " + std::to_string(scene) + " does not exist");
        used_at = gltf_pointer("scenes", size_t(scene)) + "/nodes";
        return m.scenes[size_t(scene)].nodes;
    }
    std::vector<bool> is_child(m.nodes.size(), false);
    for (const tg::Node& n : m.nodes)
        for (int c : n.children)
            if (c >= 0 && size_t(c) < is_child.size()) is_child[size_t(c)] = true;
    std::vector<int> roots;
    for (size_t i = 0; i < m.nodes.size(); ++i)
        if (!is_child[i]) roots.push_back(int(i));
    used_at = "/nodes";
    return roots;
}

// The meshes the default scene instances, each with its node chain's transform and then `placement`.
std::vector<Instance> scene_instances(const GltfFile& src, const Mat4d& placement) {
    if (src.model.meshes.empty()) src.fail("/meshes", "no meshes: expected at least one mesh");
    std::string used_at;
    const std::vector<int> roots = root_nodes(src, used_at);
    std::vector<Instance> out;
    for (size_t i = 0; i < roots.size(); ++i)
        collect_instances(src, roots[i], placement, 0, used_at + "/" + std::to_string(i), out);
    if (src.model.scenes.empty() && src.model.nodes.empty())  // bare meshes: each once, only placed
        for (size_t i = 0; i < src.model.meshes.size(); ++i) out.push_back({int(i), placement});
    if (out.empty()) src.fail(used_at, "no meshes: the default scene instances no mesh");
    return out;
}

// ---------------------------------------------------------------------------------------------
// Primitives

double determinant3(const Mat4d& m) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

void append_points(const std::vector<double>& values, const Mat4d& m, bool direction, std::vector<Vec3f>& out) {
    for (size_t i = 0; i + 2 < values.size(); i += 3) {
        const Vec3d p(values[i], values[i + 1], values[i + 2]);
        const Vec3d q = direction ? transform_direction(m, p) : transform_point(m, p);
        out.push_back(to_float(direction && q.length() > 0.0 ? q.normalized() : q));
    }
}

// " (LINES)" for a mode glTF defines, else "".
std::string mode_name(int mode) {
    static const char* const names[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP",
                                        "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
    return mode >= 0 && mode <= 6 ? std::string(" (") + names[mode] + ")" : std::string();
}

int attribute(const tg::Primitive& prim, const char* name) {
    const auto it = prim.attributes.find(name);
    return it == prim.attributes.end() ? -1 : it->second;
}

// Appends one primitive; returns whether it has TEXCOORD_0 (zeros stand in if not).
bool append_primitive(const GltfFile& src, const tg::Primitive& prim, const std::string& where, const Mat4d& world,
                      TexturedMesh& mesh) {
    if (prim.mode != TINYGLTF_MODE_TRIANGLES)
        src.fail(where + "/mode", "expected 4 (TRIANGLES), got " + std::to_string(prim.mode) + mode_name(prim.mode) +
                                      ": kao reads triangle lists only (no points, lines, strips or fans)");
    const int position = attribute(prim, "POSITION");
    if (position < 0) src.fail(where + "/attributes", "missing POSITION");
    const size_t first = mesh.positions.size(), first_index = mesh.indices.size();
    append_points(src.read(position, where + "/attributes/POSITION", 3), world, false, mesh.positions);
    const size_t count = mesh.positions.size() - first;
    const bool mirrored = determinant3(world) < 0.0;
    for (const uint32_t i : read_indices(src, prim, where, count)) mesh.indices.push_back(uint32_t(first) + i);
    if (mirrored)
        for (size_t k = first_index; k + 2 < mesh.indices.size(); k += 3) std::swap(mesh.indices[k + 1], mesh.indices[k + 2]);
    const int normal = attribute(prim, "NORMAL");
    if (normal >= 0) {
        append_points(src.read(normal, where + "/attributes/NORMAL", 3), world.inverse().transposed(), true,
                      mesh.normals);
        if (mesh.normals.size() != mesh.positions.size())
            src.fail(where + "/attributes/NORMAL", "expected as many normals as positions");
    } else {
        mesh.normals.resize(mesh.positions.size());
        compute_normals(mesh, first, first_index);
    }
    const int uv = attribute(prim, "TEXCOORD_0");
    if (uv < 0) {
        mesh.texcoords.resize(mesh.positions.size(), Vec2f(0.0f));
        return false;
    }
    const std::vector<double> st = src.read(uv, where + "/attributes/TEXCOORD_0", 2);
    for (size_t i = 0; i + 1 < st.size(); i += 2) mesh.texcoords.push_back(Vec2f(float(st[i]), float(st[i + 1])));
    if (mesh.texcoords.size() != mesh.positions.size())
        src.fail(where + "/attributes/TEXCOORD_0", "expected as many texture coordinates as positions");
    return true;
}

// ---------------------------------------------------------------------------------------------
// Materials (with GltfOptions::materials)

template <class T>
const T& element(const GltfFile& src, const std::vector<T>& array, int index, const char* name,
                 const std::string& used_at) {
    if (index < 0 || size_t(index) >= array.size())
        src.fail(used_at, std::string(name) + " " + std::to_string(index) + " does not exist (the file has " +
                              std::to_string(array.size()) + ")");
    return array[size_t(index)];
}

// Image `index` with its bytes, which must be there: a missing external file is named.
GltfImage read_image(const GltfFile& src, const GltfImageBytes& kept, int index, const std::string& used_at) {
    const tg::Image& image = element(src, src.model.images, index, "image", used_at);
    GltfImage out;
    out.where = gltf_pointer("images", size_t(index));
    out.mime_type = image.mimeType;
    if (!image.uri.empty())
        out.file = (std::filesystem::path(src.path).parent_path() / image.uri).lexically_normal().string();
    const size_t i = size_t(index);
    if (i < kept.problems.size() && !kept.problems[i].empty()) src.fail(out.where + "/bufferView", kept.problems[i]);
    if (i < kept.bytes.size()) out.bytes = kept.bytes[i];
    if (out.bytes) return out;
    if (!out.file.empty())
        src.fail(out.where + "/uri", "missing texture image: cannot read " + out.file + " (" +
                                         (std::filesystem::exists(out.file) ? "an empty file" : "no such file") + ")");
    src.fail(out.where, "the image has no data");
}

int checked_wrap(const GltfFile& src, int wrap, const std::string& where) {
    if (wrap != kGltfRepeat && wrap != kGltfClampToEdge && wrap != kGltfMirroredRepeat)
        src.fail(where, "expected 10497 (REPEAT), 33071 (CLAMP_TO_EDGE) or 33648 (MIRRORED_REPEAT), got " +
                            std::to_string(wrap));
    return wrap;
}

GltfTexture read_texture(const GltfFile& src, const GltfImageBytes& kept, const tg::TextureInfo& info,
                         const std::string& where) {
    if (info.texCoord != 0)
        src.fail(where + "/texCoord", "expected 0: kao reads the base-colour texture through TEXCOORD_0 only, got " +
                                          std::to_string(info.texCoord));
    const tg::Texture& texture = element(src, src.model.textures, info.index, "texture", where + "/index");
    const std::string at = gltf_pointer("textures", size_t(info.index));
    if (texture.source < 0) src.fail(at, "the texture has no source image (kao reads PNG/JPEG images, no texture extensions)");
    GltfTexture out;
    out.where = where;
    out.image = read_image(src, kept, texture.source, at + "/source");
    if (texture.sampler >= 0) {
        const tg::Sampler& s = element(src, src.model.samplers, texture.sampler, "sampler", at + "/sampler");
        const std::string sw = gltf_pointer("samplers", size_t(texture.sampler));
        out.wrap_s = checked_wrap(src, s.wrapS, sw + "/wrapS");
        out.wrap_t = checked_wrap(src, s.wrapT, sw + "/wrapT");
        out.mag_filter = s.magFilter == kGltfNearest ? kGltfNearest : kGltfLinear;
    }
    return out;
}

// Material `index` (-1: none, glTF's default material) as the primitive at `used_at` uses it.
GltfMaterial read_material(const GltfFile& src, const GltfImageBytes& kept, int index, const std::string& used_at) {
    GltfMaterial out;
    if (index < 0) return out;
    const tg::Material& m = element(src, src.model.materials, index, "material", used_at);
    out.index = index;
    out.name = m.name;
    out.where = gltf_pointer("materials", size_t(index));
    const tg::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() != 4)
        src.fail(out.where + "/pbrMetallicRoughness/baseColorFactor", "expected 4 numbers (linear RGBA)");
    for (size_t c = 0; c < 4; ++c) out.base_color_factor[c] = pbr.baseColorFactor[c];
    out.metallic = pbr.metallicFactor;
    out.roughness = pbr.roughnessFactor;
    if (pbr.baseColorTexture.index >= 0)
        out.base_color_texture =
            read_texture(src, kept, pbr.baseColorTexture, out.where + "/pbrMetallicRoughness/baseColorTexture");
    return out;
}

// The mesh's compact index of the primitive's material, read on its first use.
uint32_t material_of(const GltfFile& src, const GltfImageBytes& kept, const tg::Primitive& prim, const std::string& where,
                     TexturedMesh& mesh) {
    for (size_t k = 0; k < mesh.materials.size(); ++k)
        if (mesh.materials[k].index == std::max(prim.material, -1)) return uint32_t(k);
    mesh.materials.push_back(read_material(src, kept, prim.material, where + "/material"));
    return uint32_t(mesh.materials.size() - 1);
}

}  // namespace

// Area-weighted vertex normals of triangles [first_index, end) over vertices from first_vertex.
void compute_normals(TexturedMesh& mesh, size_t first_vertex, size_t first_index) {
    std::vector<Vec3f> sum(mesh.positions.size() - first_vertex, Vec3f(0.0f));
    for (size_t k = first_index; k + 2 < mesh.indices.size(); k += 3) {
        const uint32_t a = mesh.indices[k], b = mesh.indices[k + 1], c = mesh.indices[k + 2];
        const Vec3f n = (mesh.positions[b] - mesh.positions[a]).cross(mesh.positions[c] - mesh.positions[a]);
        for (uint32_t v : {a, b, c}) sum[v - first_vertex] += n;
    }
    for (size_t v = 0; v < sum.size(); ++v)
        mesh.normals[first_vertex + v] = sum[v].length() > 0.0f ? sum[v].normalized() : Vec3f(0, 0, 1);
}

TexturedMesh load_gltf_mesh(const std::string& path, const GltfOptions& options) {
    GltfImageBytes kept;
    const tg::Model model = load_gltf_model(path, options.materials ? &kept : nullptr);
    const GltfFile src{path, model};
    check_required_extensions(src);
    TexturedMesh mesh;
    std::string with_uv, without_uv;  // a primitive of each kind, for the message
    for (const Instance& inst : scene_instances(src, options.placement)) {
        const tg::Mesh& m = model.meshes[size_t(inst.mesh)];
        for (size_t p = 0; p < m.primitives.size(); ++p) {
            const std::string where = gltf_pointer("meshes", size_t(inst.mesh)) + "/primitives/" + std::to_string(p);
            (append_primitive(src, m.primitives[p], where, inst.world, mesh) ? with_uv : without_uv) = where;
            if (!options.materials) continue;
            const uint32_t material = material_of(src, kept, m.primitives[p], where, mesh);
            mesh.triangle_material.resize(mesh.triangle_count(), material);
        }
    }
    if (mesh.positions.empty()) src.fail("/meshes", "no meshes: the meshes have no vertices");
    if (with_uv.empty()) mesh.texcoords.clear();
    if (!with_uv.empty() && !without_uv.empty())
        src.fail(without_uv + "/attributes", "missing TEXCOORD_0, which " + with_uv + " has: all primitives or none");
    return mesh;
}

}  // namespace kao
