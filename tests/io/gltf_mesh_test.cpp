// glTF mesh loading: small GLB and .gltf files made here (node transforms, index types, normals,
// texture coordinates) load into the expected world-space mesh; each kind of bad file gives its
// own InputError.
#include "io/gltf_mesh.h"
#include "base/error.h"
#include "support/gltf_builder.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>
#include <cmath>
#include <filesystem>

namespace kao {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::GltfBuilder;

// A unit quad in the XY plane (normal +Z) with texture coordinates (x, y) and a uint8 index list.
GltfBuilder quad() {
    GltfBuilder b;
    const int p = b.floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3");
    const int t = b.floats({0, 0, 1, 0, 1, 1, 0, 1}, "VEC2");
    const int i = b.accessor(std::vector<uint8_t>{0, 1, 2, 0, 2, 3}, "SCALAR");
    b.doc["meshes"] = json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", p}, {"TEXCOORD_0", t}}},
                                                                  {"indices", i}}})}}});
    b.doc["nodes"] = json::array({{{"mesh", 0}}});
    b.doc["scenes"] = json::array({{{"nodes", {0}}}});
    b.doc["scene"] = 0;
    return b;
}

// A scratch folder for one test, removed again when the test ends.
struct ScratchDir {
    fs::path path;
    explicit ScratchDir(const std::string& name)
        : path(fs::temp_directory_path() / ("kao_gltf_" + name + "_" + std::to_string(::getpid()))) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~ScratchDir() {
        std::error_code ignored;
        fs::remove_all(path, ignored);
    }
    std::string write(const std::string& name, const std::vector<unsigned char>& bytes) const {
        return test::write_bytes((path / name).string(), bytes);
    }
    std::string write(const std::string& name, const std::string& text) const {
        return write(name, std::vector<unsigned char>(text.begin(), text.end()));
    }
};

void expect_near(const Vec3f& a, const Vec3f& b) {
    EXPECT_NEAR(a.x, b.x, 1e-5f);
    EXPECT_NEAR(a.y, b.y, 1e-5f);
    EXPECT_NEAR(a.z, b.z, 1e-5f);
}

// The InputError that loading `path` throws (a failure if none is thrown).
InputError load_error(const std::string& path) {
    try {
        load_gltf_mesh(path);
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << path << " loaded without an error";
    return InputError(path, "", "");
}

TEST(GltfMesh, AppliesTheNodeHierarchyAndKeepsTexcoordsAndIndices) {
    const ScratchDir dir("transform");
    GltfBuilder b = quad();
    const double h = std::sqrt(0.5);  // 90 degrees about Z: (x, y, z, w) = (0, 0, h, h)
    b.doc["nodes"] = json::array({{{"translation", {10, 0, 0}}, {"rotation", {0, 0, h, h}}, {"children", {1}}},
                                  {{"mesh", 0}, {"scale", {2, 2, 2}}}});
    const TexturedMesh m = load_gltf_mesh(dir.write("quad.glb", b.glb()));
    ASSERT_EQ(m.vertex_count(), 4u);
    // Scale 2, then the parent's rotation (x -> y), then its translation.
    expect_near(m.positions[0], Vec3f(10, 0, 0));
    expect_near(m.positions[1], Vec3f(10, 2, 0));
    expect_near(m.positions[2], Vec3f(8, 2, 0));
    expect_near(m.positions[3], Vec3f(8, 0, 0));
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    ASSERT_EQ(m.texcoords.size(), 4u);
    EXPECT_EQ(m.texcoords[2], Vec2f(1, 1));
    EXPECT_EQ(m.texcoords[3], Vec2f(0, 1));
    for (const Vec3f& n : m.normals) expect_near(n, Vec3f(0, 0, 1));  // computed: none in the file
}

TEST(GltfMesh, ReadsEveryIndexTypeMatrixNodesAndTheDefaultScene) {
    const ScratchDir dir("indices");
    GltfBuilder b;
    const int p = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const int n = b.floats({1, 0, 0, 1, 0, 0, 1, 0, 0}, "VEC3");
    const int i16 = b.accessor(std::vector<uint16_t>{2, 1, 0}, "SCALAR");
    const int i32 = b.accessor(std::vector<uint32_t>{0, 2, 1}, "SCALAR");
    const json attrs = {{"POSITION", p}, {"NORMAL", n}};
    b.doc["meshes"] = json::array({{{"primitives", json::array({{{"attributes", attrs}, {"indices", i16}},
                                                                 {{"attributes", attrs}, {"indices", i32}},
                                                                 {{"attributes", attrs}}})}}});
    // Node 1 (the default scene's) moves by (0, 0, 5) as a column-major matrix; node 0 is unused.
    b.doc["nodes"] = json::array({{{"mesh", 0}, {"translation", {100, 0, 0}}},
                                  {{"mesh", 0}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1}}}});
    b.doc["scenes"] = json::array({{{"nodes", {0}}}, {{"nodes", {1}}}});
    b.doc["scene"] = 1;
    const TexturedMesh m = load_gltf_mesh(dir.write("tris.glb", b.glb()));
    ASSERT_EQ(m.vertex_count(), 9u);
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{2, 1, 0, 3, 5, 4, 6, 7, 8}));
    expect_near(m.positions[4], Vec3f(1, 0, 5));
    expect_near(m.normals[8], Vec3f(1, 0, 0));  // the file's normals, kept
    EXPECT_TRUE(m.texcoords.empty());
}

TEST(GltfMesh, AMirroringTransformKeepsTrianglesFacingOut) {
    const ScratchDir dir("mirror");
    GltfBuilder b = quad();
    b.doc["nodes"][0]["scale"] = {-1, 1, 1};
    const TexturedMesh m = load_gltf_mesh(dir.write("mirror.glb", b.glb()));
    expect_near(m.positions[1], Vec3f(-1, 0, 0));
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 2, 1, 0, 3, 2}));
    for (const Vec3f& nrm : m.normals) expect_near(nrm, Vec3f(0, 0, 1));
}

TEST(GltfMesh, ReadsTextGltfWithAnExternalBuffer) {
    const ScratchDir dir("text");
    quad().write_gltf((dir.path / "quad.gltf").string(), "quad.bin");
    const TexturedMesh m = load_gltf_mesh((dir.path / "quad.gltf").string());
    EXPECT_EQ(m.triangle_count(), 2u);
    expect_near(m.positions[2], Vec3f(1, 1, 0));
}

TEST(GltfMesh, UnreadableAndTruncatedFilesSaySo) {
    const ScratchDir dir("truncated");
    EXPECT_NE(std::string(load_error((dir.path / "none.glb").string()).what()).find("cannot read the glTF file"),
              std::string::npos);
    std::vector<unsigned char> bytes = quad().glb();
    bytes.resize(bytes.size() / 2);
    const InputError e = load_error(dir.write("cut.glb", bytes));
    EXPECT_NE(std::string(e.what()).find("truncated GLB: the header declares"), std::string::npos) << e.what();
    const std::string text = quad().doc.dump();
    const InputError t = load_error(dir.write("cut.gltf", text.substr(0, text.size() / 2)));
    EXPECT_NE(std::string(t.what()).find("cannot load the glTF"), std::string::npos) << t.what();
}

TEST(GltfMesh, AMissingBufferIsNamed) {
    const ScratchDir dir("buffer");
    GltfBuilder b = quad();
    b.doc["buffers"] = json::array({{{"byteLength", b.bin.size()}, {"uri", "gone.bin"}}});
    const InputError e = load_error(dir.write("quad.gltf", b.doc.dump()));
    EXPECT_NE(std::string(e.what()).find("gone.bin"), std::string::npos) << e.what();

    GltfBuilder c = quad();
    c.doc["bufferViews"][0]["buffer"] = 3;
    const InputError f = load_error(dir.write("quad.glb", c.glb()));
    EXPECT_EQ(f.where(), "/bufferViews/0/buffer");
    EXPECT_NE(std::string(f.what()).find("missing buffer: buffer 3 does not exist"), std::string::npos) << f.what();
}

TEST(GltfMesh, AnUnsupportedRequiredExtensionIsNamed) {
    const ScratchDir dir("extension");
    GltfBuilder b = quad();
    b.doc["extensionsUsed"] = {"KHR_materials_unlit", "KHR_draco_mesh_compression"};
    b.doc["extensionsRequired"] = {"KHR_materials_unlit", "KHR_draco_mesh_compression"};
    const InputError e = load_error(dir.write("draco.glb", b.glb()));
    EXPECT_EQ(e.where(), "/extensionsRequired/1");
    EXPECT_NE(std::string(e.what()).find("requires the extension \"KHR_draco_mesh_compression\""), std::string::npos);
}

TEST(GltfMesh, PrimitivesMustBeTrianglesWithPositions) {
    const ScratchDir dir("primitive");
    GltfBuilder b = quad();
    b.doc["meshes"][0]["primitives"][0]["attributes"].erase("POSITION");
    const InputError e = load_error(dir.write("nopos.glb", b.glb()));
    EXPECT_EQ(e.where(), "/meshes/0/primitives/0/attributes");
    EXPECT_NE(std::string(e.what()).find("missing POSITION"), std::string::npos);

    GltfBuilder dangling = quad();
    dangling.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 42;
    const InputError d = load_error(dir.write("dangling.glb", dangling.glb()));
    EXPECT_EQ(d.where(), "/meshes/0/primitives/0/attributes/POSITION");
    EXPECT_NE(std::string(d.what()).find("missing accessor: accessor 42 does not exist (the file has 3)"), std::string::npos)
        << d.what();

    GltfBuilder lines = quad();
    lines.doc["meshes"][0]["primitives"][0]["mode"] = 1;
    const InputError l = load_error(dir.write("lines.glb", lines.glb()));
    EXPECT_EQ(l.where(), "/meshes/0/primitives/0/mode");
    EXPECT_NE(std::string(l.what()).find("TRIANGLES"), std::string::npos);

    GltfBuilder big = quad();
    big.bin[big.doc["bufferViews"][2]["byteOffset"].get<size_t>() + 4] = 9;  // index 9 of 4 vertices
    EXPECT_NE(std::string(load_error(dir.write("index.glb", big.glb())).what()).find("not below the vertex count 4"),
              std::string::npos);
}

TEST(GltfMesh, TexcoordsOnSomePrimitivesOnlyIsAnError) {
    const ScratchDir dir("texcoords");
    GltfBuilder b = quad();
    json untextured = b.doc["meshes"][0]["primitives"][0];
    untextured["attributes"].erase("TEXCOORD_0");
    b.doc["meshes"][0]["primitives"].push_back(untextured);
    const InputError e = load_error(dir.write("mixed.glb", b.glb()));
    EXPECT_EQ(e.where(), "/meshes/0/primitives/1/attributes");
    EXPECT_NE(std::string(e.what()).find("missing TEXCOORD_0"), std::string::npos) << e.what();
}

// With materials: the primitives' materials in order of first use (an unused one unread), a
// primitive without one as index -1; broken texture references are named, and are nothing to a
// load that reads geometry only.
TEST(GltfMesh, MaterialsAreReadOnRequestInOrderOfFirstUse) {
    const ScratchDir dir("materials");
    GltfBuilder b = quad();
    json untextured = b.doc["meshes"][0]["primitives"][0];
    b.doc["meshes"][0]["primitives"][0]["material"] = 1;
    b.doc["meshes"][0]["primitives"].push_back(untextured);  // no material
    b.doc["materials"] = json::array(
        {{{"name", "unused"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 7}}}}}},
         {{"name", "paint"},
          {"pbrMetallicRoughness", {{"baseColorFactor", {0.25, 0.5, 0.75, 1}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.3}}}}});
    GltfOptions with_materials;
    with_materials.materials = true;
    const TexturedMesh m = load_gltf_mesh(dir.write("paint.glb", b.glb()), with_materials);
    ASSERT_EQ(m.materials.size(), 2u);
    EXPECT_EQ(m.materials[0].index, 1);
    EXPECT_EQ(m.materials[0].name, "paint");
    EXPECT_EQ(m.materials[0].base_color_factor[1], 0.5);
    EXPECT_EQ(m.materials[0].metallic, 0.0);
    EXPECT_EQ(m.materials[0].roughness, 0.3);
    EXPECT_FALSE(m.materials[0].base_color_texture);
    EXPECT_EQ(m.materials[1].index, -1);
    EXPECT_EQ(m.triangle_material, (std::vector<uint32_t>{0, 0, 1, 1}));

    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    const std::string dangling = dir.write("dangling.glb", b.glb());
    EXPECT_TRUE(load_gltf_mesh(dangling).materials.empty()) << "geometry only: materials unread";
    try {
        load_gltf_mesh(dangling, with_materials);
        ADD_FAILURE() << "a dangling texture index loaded";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where(), "/materials/0/pbrMetallicRoughness/baseColorTexture/index");
        EXPECT_NE(std::string(e.what()).find("texture 7 does not exist (the file has 0)"), std::string::npos) << e.what();
    }

    // A texture whose image's buffer view reaches past the buffer.
    b.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 0;
    b.doc["textures"] = json::array({{{"source", 0}}});
    b.doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 100000}});
    b.doc["images"] = json::array({{{"bufferView", b.doc["bufferViews"].size() - 1}, {"mimeType", "image/png"}}});
    try {
        load_gltf_mesh(dir.write("overrun.glb", b.glb()), with_materials);
        ADD_FAILURE() << "an image past its buffer loaded";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where(), "/images/0/bufferView");
        EXPECT_NE(std::string(e.what()).find("reaches past the end of buffer 0"), std::string::npos) << e.what();
    }
}

TEST(GltfMesh, AFileWithoutMeshesSaysSo) {
    const ScratchDir dir("empty");
    GltfBuilder b = quad();
    b.doc.erase("meshes");
    b.doc["nodes"] = json::array({json::object()});
    const InputError e = load_error(dir.write("nomesh.glb", b.glb()));
    EXPECT_EQ(e.where(), "/meshes");
    EXPECT_NE(std::string(e.what()).find("no meshes"), std::string::npos);
}

}  // namespace
}  // namespace kao
