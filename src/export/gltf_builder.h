// GltfBuilder: a glTF 2.0 model assembled in memory and written as one binary .glb (tinygltf).
// Every array goes into the one buffer, 4-byte aligned, with its own bufferView and accessor
// (POSITION accessors carry the min/max the specification requires); images are PNG bytes in a
// bufferView. Used by the face export (export/face_export.h); small enough to serve any other.
#pragma once
#include "base/math.h"
#include <tiny_gltf.h>
#include <cstdint>
#include <string>
#include <vector>

namespace kao {

class GltfBuilder {
public:
    GltfBuilder();

    // Accessors over new bufferViews; the index of the accessor. `target`: ARRAY_BUFFER (34962)
    // for vertex data, ELEMENT_ARRAY_BUFFER (34963) for indices, 0 for animation data.
    int add_vec3(const std::vector<Vec3f>& v, bool with_bounds, int target = 34962);
    int add_vec2(const std::vector<Vec2f>& v, int target = 34962);
    int add_vec4(const std::vector<float>& xyzw, int target = 0);  // 4 floats per element
    int add_scalars(const std::vector<float>& s, bool with_bounds, int target = 0);
    int add_indices(const std::vector<uint32_t>& i);
    // A PNG image in a bufferView; the index of the image.
    int add_png(const std::vector<unsigned char>& png, const std::string& name);

    tinygltf::Model& model() { return model_; }
    // Uses the KHR_lights_punctual extension (declared in extensionsUsed).
    void use_extension(const std::string& name);

    // Writes the model as .glb to `path` (a RenderError naming it on failure).
    void write_glb(const std::string& path);

private:
    int add_view(const void* data, size_t bytes, int target);
    int add_accessor(int view, int component, int type, size_t count, std::vector<double> min = {},
                     std::vector<double> max = {});
    tinygltf::Model model_;
};

}  // namespace kao
