// Test support: glTF scenes written with tinygltf; see gltf_scene.h.
#include "support/gltf_scene.h"
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace kao::test {

namespace tg = tinygltf;

namespace {

// Appends `bytes` to buffer 0 (4-byte aligned) as a new buffer view; its index.
int add_view(tg::Model& m, const void* bytes, size_t size) {
    std::vector<unsigned char>& data = m.buffers[0].data;
    while (data.size() % 4) data.push_back(0);
    tg::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = size;
    const auto* b = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), b, b + size);
    m.bufferViews.push_back(view);
    return int(m.bufferViews.size() - 1);
}

template <class T>
int add_accessor(tg::Model& m, const std::vector<T>& values, int component_type, int type, size_t count) {
    tg::Accessor a;
    a.bufferView = add_view(m, values.data(), values.size() * sizeof(T));
    a.componentType = component_type;
    a.type = type;
    a.count = count;
    m.accessors.push_back(a);
    return int(m.accessors.size() - 1);
}

// The base-colour texture of image `image` through one sampler.
int add_texture(tg::Model& m, int image, int mag_filter) {
    tg::Sampler s;
    s.magFilter = mag_filter;
    m.samplers.push_back(s);
    tg::Texture t;
    t.source = image;
    t.sampler = int(m.samplers.size() - 1);
    m.textures.push_back(t);
    return int(m.textures.size() - 1);
}

// Images are the test's own business: tinygltf's writer keeps their uri and writes no file.
bool write_no_image(const std::string*, const std::string*, const tg::Image*, bool, std::string*, void*) {
    return false;
}

}  // namespace

tg::Model quad_model(const QuadScene& q) {
    tg::Model m;
    m.asset.version = "2.0";
    m.asset.generator = "kao tests";
    m.buffers.emplace_back();
    const int p = add_accessor(m, std::vector<float>{-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0},
                               TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 4);
    m.accessors[size_t(p)].minValues = {-0.5, -0.5, 0};
    m.accessors[size_t(p)].maxValues = {0.5, 0.5, 0};
    const int n = add_accessor(m, std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, TINYGLTF_COMPONENT_TYPE_FLOAT,
                               TINYGLTF_TYPE_VEC3, 4);
    const int uv = add_accessor(m, std::vector<float>{0, 1, 1, 1, 1, 0, 0, 0}, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                TINYGLTF_TYPE_VEC2, 4);
    const int idx = add_accessor(m, std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                 TINYGLTF_TYPE_SCALAR, 6);

    tg::Material mat;
    mat.name = "quad";
    mat.pbrMetallicRoughness.baseColorFactor.assign(q.base_color_factor.begin(), q.base_color_factor.end());
    mat.pbrMetallicRoughness.metallicFactor = q.metallic;
    mat.pbrMetallicRoughness.roughnessFactor = q.roughness;
    if (!q.png.empty() || !q.image_uri.empty()) {
        tg::Image image;
        if (!q.png.empty()) {
            image.bufferView = add_view(m, q.png.data(), q.png.size());
            image.mimeType = q.mime_type;
        } else {
            image.uri = q.image_uri;
        }
        m.images.push_back(image);
        mat.pbrMetallicRoughness.baseColorTexture.index = add_texture(m, int(m.images.size() - 1), q.mag_filter);
    }
    m.materials.push_back(mat);

    tg::Primitive prim;
    prim.attributes = {{"POSITION", p}, {"NORMAL", n}, {"TEXCOORD_0", uv}};
    prim.indices = idx;
    prim.material = 0;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    tg::Mesh mesh;
    mesh.primitives.push_back(prim);
    m.meshes.push_back(mesh);

    tg::Node parent, child;
    parent.translation.assign(q.parent_translation.begin(), q.parent_translation.end());
    parent.rotation.assign(q.parent_rotation.begin(), q.parent_rotation.end());
    parent.children = {1};
    child.mesh = 0;
    child.scale = {q.child_scale, q.child_scale, q.child_scale};
    m.nodes = {parent, child};
    tg::Scene scene;
    scene.nodes = {0};
    m.scenes.push_back(scene);
    m.defaultScene = 0;
    return m;
}

void write_glb(const tg::Model& model, const std::string& path) {
    tg::TinyGLTF writer;
    writer.SetImageWriter(write_no_image, nullptr);
    ASSERT_TRUE(writer.WriteGltfSceneToFile(&model, path, false, true, false, true)) << path;
}

void write_gltf(tg::Model model, const std::string& path, const std::string& bin_name) {
    model.buffers[0].uri = bin_name;
    tg::TinyGLTF writer;
    writer.SetImageWriter(write_no_image, nullptr);
    ASSERT_TRUE(writer.WriteGltfSceneToFile(&model, path, false, false, true, false)) << path;
}

std::vector<unsigned char> image_bytes(const std::string& extension, int width, int height, const std::vector<uint8_t>& rgb) {
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / ("kao_image_" + std::to_string(::getpid()) + "." + extension);
    auto out = OIIO::ImageOutput::create(file.string());
    EXPECT_TRUE(out);
    if (!out) return {};
    EXPECT_TRUE(out->open(file.string(), OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8)));
    EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, rgb.data()));
    out->close();
    std::ifstream in(file, std::ios::binary);
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::filesystem::remove(file);
    return bytes;
}

std::vector<unsigned char> two_column_png(const std::array<uint8_t, 3>& left, const std::array<uint8_t, 3>& right) {
    std::vector<uint8_t> rgb;
    for (int row = 0; row < 2; ++row)
        for (const auto& texel : {left, right}) rgb.insert(rgb.end(), texel.begin(), texel.end());
    return image_bytes("png", 2, 2, rgb);
}

}  // namespace kao::test
