// LoadedShot: the shot kept, bound, and its renderer made.
#include "batch/loaded_shot.h"

namespace kao {

LoadedShot::LoadedShot(Shot&& shot, DecodedPhotos& photos)
    : shot_(std::move(shot)), binding_(bind_shot(shot_, photos)), renderer_(binding_.renderer()) {}

}  // namespace kao
