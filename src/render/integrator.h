// The integrator: renders one frame of a RayScene through a FilmCamera into a Film. Direct
// lighting from every emitter (each with its own shadow-ray count per camera sample) with
// ray-traced shadows, plus the shader's emission (the photo look, diagnostic shaders); shadow
// catchers turn the shadow they receive into alpha and the `shadow` AOV; tent-filtered pixels by
// filter importance sampling; data AOVs (Z, N, P, partId, motion) from the ray through the pixel
// centre; motion blur: each camera sample at a stratified time over the shutter, traced (with its
// shadow rays) at that time; TBB over 16x16 tiles; every sample from the counter-based
// PixelSampler.
#pragma once
#include "render/emitter.h"
#include "render/film.h"
#include "render/film_camera.h"
#include "render/motion_span.h"
#include "render/ray_scene.h"
#include "base/stop_request.h"
#include "render/shader.h"
#include "render/shutter_camera.h"
#include "scene/shot.h"
#include <vector>

namespace kao {

struct IntegratorSettings {
    int samples = 16;
    double filter_width_px = 2.0;
    int64_t frame_key = 0;                // the frame number: seeds the sampler
    std::vector<FramePart> slot_part;     // per shading slot, for the partId AOV
    float frame_time = 0;                 // the frame's own ray time in the shutter: the pixel-centre rays'
    const StopRequest* stop = nullptr;    // polled per tile: render_image throws Stopped once it is set
};

struct RenderStats {
    uint64_t rays = 0;  // camera, shadow and pixel-centre rays traced
};

// A blank film for the format: the display window grown by `overscan_percent` of its width and
// height on every side, with the buffers of the chosen AOVs.
// The pixels the overscan adds on each end of a display dimension of `side` pixels.
int overscan_pixels(int side, double overscan_percent);
Film make_film(const Format& format, double overscan_percent, const AovSelection& aovs);

// Fills `film` (from make_film). Shaders: one per shading slot (index = slot); emitters: the
// frame's lights, owned by the caller. Camera samples get shutter times (motion blur) when the
// camera or the scene has more than one time step. `motion`: what the motion AOV measures
// (null: nothing moves, the AOV stays zero). Throws Stopped (the film half filled) when
// settings.stop is requested.
void render_image(const RayScene& scene, const ShutterCamera& camera, const std::vector<const SurfaceShader*>& shaders,
                  const std::vector<const Emitter*>& emitters, const IntegratorSettings& settings, Film& film,
                  RenderStats* stats = nullptr, const MotionSpan* motion = nullptr);

}  // namespace kao
