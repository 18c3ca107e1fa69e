// LoadedShot: a shot with everything it names loaded and bound (photos, textures, environment
// images, OCIO config, face builds): what `kao check` validates and `kao render` renders from.
// Building one is the batch's start-up; a missing or corrupt file is an InputError here, before
// any frame renders.
#pragma once
#include "io/color_config.h"
#include "batch/light_binding.h"
#include "batch/shader_binding.h"
#include "render/frame_renderer.h"
#include "scene/shot.h"
#include <memory>

namespace kao {

class LoadedShot {
public:
    explicit LoadedShot(Shot shot);
    LoadedShot(const LoadedShot&) = delete;
    LoadedShot& operator=(const LoadedShot&) = delete;

    const Shot& shot() const { return shot_; }
    const ColorConfig& color() const { return *color_; }
    const FrameRenderer& renderer() const { return *renderer_; }

private:
    Shot shot_;
    BoundShaders shaders_;
    BoundLights lights_;
    std::shared_ptr<const ColorConfig> color_;
    std::unique_ptr<FrameRenderer> renderer_;  // refers to the members above
};

}  // namespace kao
