// Shader binding: the shader object for each of a shot's surfaces, from its material.
#pragma once
#include "render/shader.h"
#include "scene/shot.h"
#include <memory>
#include <vector>

namespace kao {

struct BoundShaders {
    std::vector<std::unique_ptr<SurfaceShader>> owned;
    std::vector<const SurfaceShader*> per_surface() const {
        std::vector<const SurfaceShader*> v;
        for (const auto& s : owned) v.push_back(s.get());
        return v;
    }
};

BoundShaders bind_shaders(const Shot& shot);

}  // namespace kao
