// Light binding: the emitters (render/) for a shot's light descriptions (scene/lights.h), with
// colours taken into the working space and environment images loaded through OpenImageIO.
#pragma once
#include "io/color_config.h"
#include "render/emitter.h"
#include "scene/shot.h"
#include <memory>
#include <vector>

namespace kao {

struct BoundLights {
    std::vector<std::unique_ptr<Emitter>> owned;
    std::vector<const Emitter*> emitters() const {
        std::vector<const Emitter*> v;
        for (const auto& e : owned) v.push_back(e.get());
        return v;
    }
};

// Colours and environment images taken into `color`'s working space (the shot's colour config).
BoundLights bind_lights(const Shot& shot, const ColorConfig& color);

}  // namespace kao
