// Shot binding: the colour config first (the shaders' photos and the lights' images are converted
// by it), then the shaders and the lights in slot order.
#include "batch/shot_binding.h"

namespace kao {

std::unique_ptr<FrameRenderer> ShotBinding::renderer() const {
    return std::make_unique<FrameRenderer>(shot, shaders.per_surface(), lights.emitters());
}

ShotBinding bind_shot(const Shot& shot, DecodedPhotos& photos) {
    std::shared_ptr<const ColorConfig> color = color_config_of(shot);
    BoundShaders shaders = bind_shaders(shot, *color, photos);
    BoundLights lights = bind_lights(shot, *color);
    return ShotBinding{shot, std::move(color), std::move(shaders), std::move(lights)};
}

}  // namespace kao
