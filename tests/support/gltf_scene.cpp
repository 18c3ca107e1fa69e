// Test support: the glTF quad scene and test images; see gltf_scene.h.
#include "support/gltf_scene.h"
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace kao::test {

using nlohmann::json;

GltfBuilder quad_gltf(const QuadScene& q) {
    GltfBuilder b;
    b.doc["asset"]["generator"] = "kao tests";
    const int p = b.floats({-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0}, "VEC3");
    b.doc["accessors"][size_t(p)]["min"] = {-0.5, -0.5, 0};
    b.doc["accessors"][size_t(p)]["max"] = {0.5, 0.5, 0};
    const int n = b.floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
    const int uv = b.floats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");
    const int idx = b.accessor(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, "SCALAR");

    json pbr = {{"baseColorFactor", q.base_color_factor}, {"metallicFactor", q.metallic}, {"roughnessFactor", q.roughness}};
    if (!q.png.empty() || !q.image_uri.empty()) {
        const json image = q.png.empty() ? json{{"uri", q.image_uri}}
                                         : json{{"bufferView", b.view(q.png.data(), q.png.size())}, {"mimeType", q.mime_type}};
        b.doc["images"] = json::array({image});
        b.doc["samplers"] = json::array({q.mag_filter < 0 ? json::object() : json{{"magFilter", q.mag_filter}}});
        b.doc["textures"] = json::array({{{"source", 0}, {"sampler", 0}}});
        pbr["baseColorTexture"] = {{"index", 0}};
    }
    b.doc["materials"] = json::array({{{"name", "quad"}, {"pbrMetallicRoughness", pbr}}});
    const json attributes = {{"POSITION", p}, {"NORMAL", n}, {"TEXCOORD_0", uv}};
    const json primitive = {{"attributes", attributes}, {"indices", idx}, {"material", 0}, {"mode", 4}};
    b.doc["meshes"] = json::array({{{"primitives", json::array({primitive})}}});
    b.doc["nodes"] = json::array({{{"translation", q.parent_translation}, {"rotation", q.parent_rotation}, {"children", {1}}},
                                  {{"mesh", 0}, {"scale", {q.child_scale, q.child_scale, q.child_scale}}}});
    b.doc["scenes"] = json::array({{{"nodes", {0}}}});
    b.doc["scene"] = 0;
    return b;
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
