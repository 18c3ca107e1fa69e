// LoadedShot: a shot with everything it names loaded and bound (photos, textures, environment
// images, OCIO config, face builds): what `kao check` validates and `kao render` renders from.
// Building one is the batch's start-up (batch/shot_binding, the one way from a shot to a renderer);
// a missing or corrupt file is an InputError here, before any frame renders.
#pragma once
#include "batch/shot_binding.h"
#include "scene/shot.h"
#include <memory>

namespace kao {

class LoadedShot {
public:
    // The shot is moved in, not copied; `photos` may already hold the photos load_shot decoded.
    LoadedShot(Shot&& shot, DecodedPhotos& photos);
    LoadedShot(const LoadedShot&) = delete;
    LoadedShot& operator=(const LoadedShot&) = delete;

    const Shot& shot() const { return shot_; }
    const ColorConfig& color() const { return *binding_.color; }
    const FrameRenderer& renderer() const { return *renderer_; }

private:
    Shot shot_;
    ShotBinding binding_;                      // refers to shot_
    std::unique_ptr<FrameRenderer> renderer_;  // refers to the members above
};

}  // namespace kao
