// The integrator: renders one frame of a RayScene through a FilmCamera into a Film. Direct
// lighting from one distant light with ray-traced shadows, plus a sky term with occlusion (one
// cosine-distributed sky ray per sample), plus the shader's emission (zero but for diagnostic
// shaders such as zebra); tent-filtered pixels by filter importance sampling;
// TBB over 16x16 tiles; every sample from the counter-based PixelSampler.
#pragma once
#include "render/film.h"
#include "render/film_camera.h"
#include "render/ray_scene.h"
#include "render/shader.h"
#include "scene/shot.h"
#include <vector>

namespace kao {

struct IntegratorSettings {
    int samples = 16;
    double filter_width_px = 2.0;
    int64_t frame_key = 0;  // the frame number: seeds the sampler
};

struct RenderStats {
    uint64_t rays = 0;  // camera, shadow and sky rays traced
};

// Shaders, one per shot surface (index = surface index).
Film render_image(const RayScene& scene, const FilmCamera& camera, const Format& format,
                  const std::vector<const SurfaceShader*>& shaders, const DistantLight& light,
                  const Sky& sky, const IntegratorSettings& settings, RenderStats* stats = nullptr);

}  // namespace kao
