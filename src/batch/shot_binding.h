// Shot binding: the one way from a shot to a renderer. The shot's colour config (one per shot:
// ColorConfig::shared), a shader per shading slot (batch/shader_binding: the faces' photos from the
// run's DecodedPhotos), an emitter per light (batch/light_binding), and the FrameRenderer over them.
// batch::LoadedShot (kao render, kao check) holds one; the inspection renders, the export's bake,
// tools/bench and the tests bind through it too.
#pragma once
#include "io/color_config.h"
#include "io/decoded_photos.h"
#include "batch/light_binding.h"
#include "batch/shader_binding.h"
#include "render/frame_renderer.h"
#include "scene/shot.h"
#include <memory>

namespace kao {

struct ShotBinding {
    const Shot& shot;  // the caller's, which must outlive the binding and its renderers
    std::shared_ptr<const ColorConfig> color;
    BoundShaders shaders;  // a caller may replace a slot's shader before making the renderer
    BoundLights lights;

    // A renderer of the shot with these shaders and lights (it refers to them).
    std::unique_ptr<FrameRenderer> renderer() const;
};

// Binds `shot`; a missing or corrupt file it names is an InputError here, before any frame renders.
ShotBinding bind_shot(const Shot& shot, DecodedPhotos& photos);

}  // namespace kao
