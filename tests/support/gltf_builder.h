// Test support for glTF input: a glTF document built up as JSON with its binary buffer, accessor
// by accessor, written out as a GLB (the tests make their own small fixture files).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace kao::test {

struct GltfBuilder {
    nlohmann::json doc = {{"asset", {{"version", "2.0"}}}};
    std::vector<unsigned char> bin;

    // A FLOAT accessor of `type` ("SCALAR", "VEC3", "VEC4") over `values`; its index.
    int floats(const std::vector<float>& values, const char* type);
    // The GLB file: JSON chunk, then the binary chunk (the buffer; none if it is empty).
    std::vector<unsigned char> glb() const;
};

// Writes bytes to `path` (which must be in an existing folder); the path.
std::string write_bytes(const std::string& path, const std::vector<unsigned char>& bytes);

}  // namespace kao::test
