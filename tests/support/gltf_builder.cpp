// glTF test support: see gltf_builder.h.
#include "support/gltf_builder.h"
#include <cstring>
#include <filesystem>
#include <fstream>

namespace kao::test {

namespace {

size_t components_of(const std::string& type) { return type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : 4; }

}  // namespace

int GltfBuilder::view(const void* bytes, size_t size) {
    while (bin.size() % 4) bin.push_back(0);
    const size_t offset = bin.size();
    bin.resize(offset + size);
    if (size > 0) std::memcpy(bin.data() + offset, bytes, size);
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}});
    return int(doc["bufferViews"].size() - 1);
}

int GltfBuilder::accessor_over(int view, int component_type, const char* type, size_t values) {
    doc["accessors"].push_back({{"bufferView", view},
                                {"componentType", component_type},
                                {"count", values / components_of(type)},
                                {"type", type}});
    return int(doc["accessors"].size() - 1);
}

std::vector<unsigned char> GltfBuilder::glb() const {
    nlohmann::json d = doc;
    if (!bin.empty()) d["buffers"] = nlohmann::json::array({{{"byteLength", bin.size()}}});
    std::string text = d.dump();
    while (text.size() % 4) text += ' ';
    std::vector<unsigned char> body = bin;
    while (body.size() % 4) body.push_back(0);
    std::vector<unsigned char> out = {'g', 'l', 'T', 'F'};
    const auto u32 = [&out](uint32_t v) {
        for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
    };
    u32(2);
    u32(uint32_t(12 + 8 + text.size() + (body.empty() ? 0 : 8 + body.size())));
    u32(uint32_t(text.size()));
    u32(0x4E4F534Au);  // "JSON"
    out.insert(out.end(), text.begin(), text.end());
    if (body.empty()) return out;  // no buffer: no binary chunk
    u32(uint32_t(body.size()));
    u32(0x004E4942u);  // "BIN\0"
    out.insert(out.end(), body.begin(), body.end());
    return out;
}

std::string GltfBuilder::write_glb(const std::string& path) const { return write_bytes(path, glb()); }

void GltfBuilder::write_gltf(const std::string& path, const std::string& bin_name) const {
    nlohmann::json d = doc;
    if (!bin.empty()) {
        d["buffers"] = nlohmann::json::array({{{"byteLength", bin.size()}, {"uri", bin_name}}});
        write_bytes((std::filesystem::path(path).parent_path() / bin_name).string(), bin);
    }
    std::ofstream(path) << d.dump(2);
}

std::string write_bytes(const std::string& path, const std::vector<unsigned char>& bytes) {
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    return path;
}

void add_morph_weight_take(GltfBuilder& b, const std::vector<std::string>& target_names, const std::vector<float>& times,
                           const std::vector<float>& weights) {
    using nlohmann::json;
    const int positions = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    json targets = json::array();
    for (size_t k = 0; k < target_names.size(); ++k) targets.push_back({{"POSITION", positions}});
    b.doc["meshes"] = json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", positions}}}, {"targets", targets}}})},
                                    {"extras", {{"targetNames", target_names}}}}});
    b.doc["nodes"] = json::array({{{"mesh", 0}}});
    const int input = b.floats(times, "SCALAR"), output = b.floats(weights, "SCALAR");
    b.doc["animations"] = json::array(
        {{{"samplers", json::array({{{"input", input}, {"output", output}, {"interpolation", "LINEAR"}}})},
          {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}})}}});
}

}  // namespace kao::test
