// LoadedShot: binding in the order the renderer needs.
#include "batch/loaded_shot.h"

namespace kao {

LoadedShot::LoadedShot(Shot shot)
    : shot_(std::move(shot)),
      shaders_(bind_shaders(shot_)),
      lights_(bind_lights(shot_)),
      color_(color_config_of(shot_)),
      renderer_(std::make_unique<FrameRenderer>(shot_, shaders_.per_surface(), lights_.emitters())) {}

}  // namespace kao
