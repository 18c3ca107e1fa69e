// Shader binding: every surface is Lambert with its albedo, for now (face shaders: issue 5).
#include "io/shader_binding.h"
#include "shaders/lambert.h"

namespace kao {

BoundShaders bind_shaders(const Shot& shot) {
    BoundShaders b;
    for (const Surface& s : shot.surfaces) b.owned.push_back(std::make_unique<LambertShader>(to_float(s.material.albedo)));
    return b;
}

}  // namespace kao
