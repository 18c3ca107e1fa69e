// The integrator: renders one frame of a RayScene through a FilmCamera into a Film. Direct
// lighting from every emitter (each with its own shadow-ray count per camera sample) with
// ray-traced shadows, plus the shader's emission (the photo look, diagnostic shaders); shadow
// catchers turn the shadow they receive into alpha and the `shadow` AOV; tent-filtered pixels by
// filter importance sampling; data AOVs (Z, N, P, partId, motion) from the ray through the pixel
// centre; motion blur: each camera sample at a stratified time over the shutter, traced (with its
// shadow rays) at that time; TBB over 16x16 tiles, none traced outside the raster rectangle
// the scene can reach (camera_reach); every sample from the counter-based PixelSampler.
#pragma once
#include "render/emitter.h"
#include "image/film.h"
#include "render/film_camera.h"
#include "render/irradiance_sh.h"
#include "render/motion_span.h"
#include "render/ray_scene.h"
#include "base/stop_request.h"
#include "render/shader.h"
#include "render/shutter_camera.h"
#include "scene/shot.h"
#include <optional>
#include <vector>

namespace kao {

struct IntegratorSettings {
    int samples = 16;
    double filter_width_px = 2.0;
    int64_t frame_key = 0;                // the frame number: seeds the sampler
    std::vector<FramePart> slot_part;     // per shading slot, for the partId AOV
    float frame_time = 0;                 // the frame's own time in the shutter, the pixel-centre rays' time
    const StopRequest* stop = nullptr;    // polled per tile: render_image throws Stopped once it is set
    // The fast preview's shortcuts (RenderSettings::preview_fast): every camera sample through its
    // pixel's centre at the frame's time, its hit giving the data AOVs too (no second ray); and
    // at most this many samples per emitter (0: each emitter's own).
    bool centre_samples = false;
    int max_light_samples = 0;
    // Per emitter (as indexed in render_image's `emitters`; past the end or null: sampled): the
    // unshadowed irradiance it gives instead, on the shader's albedo as on a diffuse surface, with
    // no rays (the fast preview's environment, render/preview_fast.h).
    std::vector<const IrradianceSH*> emitter_irradiance;
    // Tiles outside the raster rectangle the scene's box projects to trace no rays: they would meet
    // nothing (RenderStats::culled; the same film either way, tests/render/integrator_test).
    bool cull_outside_scene = true;
    bool time_rays = false;               // measure RenderStats' seconds per ray kind (tools/bench)
    RayPacking camera_packing = RayPacking::Packets8;  // the camera samples' rays (same hits either way)
};

// The rays of one kind a frame traced, and (with IntegratorSettings::time_rays) the seconds spent
// tracing them, summed over threads: inside RayScene's calls (for camera and pixel-centre rays,
// the packets' filling and unpacking too).
struct RayKindStats {
    uint64_t rays = 0;
    double seconds = 0;
    double rays_per_second() const { return seconds > 0 ? double(rays) / seconds : 0.0; }
};

struct RenderStats {
    uint64_t rays = 0;  // camera, shadow and pixel-centre rays traced
    // By kind: the camera samples' rays (traced in packets), the pixel-centre rays of the data AOVs,
    // shadow rays toward lights at a distance or in a direction (distant, sphere, rect), and
    // environment rays (toward the lights that escaping rays see: sky and lat-long environment,
    // from the light's own samples and the shader's alike).
    RayKindStats camera, pixel_centre, shadow, environment;
    RayKindStats camera_making;  // the camera samples' rays made (sampler, filter, camera) before tracing
    // Camera and pixel-centre rays not traced: their tile lies outside the raster rectangle the
    // scene's box projects to, so they meet nothing (a still camera; render_image's camera_reach).
    RayKindStats culled;
};

// The raster rectangle outside which no ray from `camera` meets the scene, for samples that stray
// up to `radius` pixels from their pixel's centre: the scene's box projected, grown by the radius
// and a pixel for rounding (empty: an empty scene); nullopt, anywhere, when the box reaches
// behind the camera. The integrator traces no tile outside it (IntegratorSettings::cull_outside_scene).
std::optional<Imath::Box2d> camera_reach(const RayScene& scene, const FilmCamera& camera, float radius);

// A blank film for the format: the display window grown by `overscan_percent` of its width and
// height on every side, with the buffers of the chosen AOVs.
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
