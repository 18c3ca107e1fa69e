// Shader binding: the shader object for each of a shot's surfaces, from its material (one part
// of batch/shot_binding, the way from a shot to a renderer).
#pragma once
#include "io/color_config.h"
#include "io/decoded_photos.h"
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

// The faces' photos come from `photos`, decoded through `color` (the shot's colour config).
BoundShaders bind_shaders(const Shot& shot, const ColorConfig& color, DecodedPhotos& photos);

}  // namespace kao
