// Test support for glTF input: a glTF document built up as JSON with its binary buffer, accessor
// by accessor, written out as a GLB or as .gltf text with the buffer beside it (the tests make
// their own small fixture files, broken ones too: the JSON is theirs to edit).
#pragma once
#include <nlohmann/json.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace kao::test {

struct GltfBuilder {
    nlohmann::json doc = {{"asset", {{"version", "2.0"}}}};
    std::vector<unsigned char> bin;  // buffer 0 (its "buffers" entry is written with the file)

    // `size` bytes appended to the buffer (4-byte aligned) as a new buffer view; its index.
    int view(const void* bytes, size_t size);
    // An accessor of `type` ("SCALAR", "VEC2", "VEC3", "VEC4") over `values`, its component type
    // that of T (uint8_t, uint16_t, uint32_t or float); its index.
    template <class T>
    int accessor(const std::vector<T>& values, const char* type) {
        return accessor_over(view(values.data(), values.size() * sizeof(T)), component_type(T{}), type, values.size());
    }
    int floats(const std::vector<float>& values, const char* type) { return accessor(values, type); }

    // The GLB file: JSON chunk, then the binary chunk (the buffer; none if it is empty).
    std::vector<unsigned char> glb() const;
    // The GLB written to `path` (in an existing folder); the path.
    std::string write_glb(const std::string& path) const;
    // The document written as .gltf text to `path`, the buffer (if any) as `bin_name` beside it.
    void write_gltf(const std::string& path, const std::string& bin_name) const;

private:
    static int component_type(uint8_t) { return 5121; }
    static int component_type(uint16_t) { return 5123; }
    static int component_type(uint32_t) { return 5125; }
    static int component_type(float) { return 5126; }
    int accessor_over(int view, int component_type, const char* type, size_t values);
};

// A morph-weight take in `b`: one mesh (a triangle) with a morph target per name in
// `target_names` (its extras.targetNames), one node, and animation 0 driving the node's weights
// linearly at `times` (seconds) with `weights` (target_names.size() per time).
void add_morph_weight_take(GltfBuilder& b, const std::vector<std::string>& target_names, const std::vector<float>& times,
                           const std::vector<float>& weights);

// Writes bytes to `path` (which must be in an existing folder); the path.
std::string write_bytes(const std::string& path, const std::vector<unsigned char>& bytes);

}  // namespace kao::test
