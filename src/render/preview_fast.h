// The fast preview (`kao render --preview-fast`, `tools/bench --preview`): what it changes in a
// shot's render settings, in one place. One sample per pixel, traced through the pixel's centre
// at the frame's time, whose hit also gives the data AOVs (no second ray); one sample per light
// that has a position (distant, sphere, rect); the lights that escaping rays see (sky,
// environment) as their unshadowed irradiance on the albedo, nine spherical-harmonic
// coefficients made once per shot (render/irradiance_sh.h: no rays, no noise; their shadows and
// specular glints are the preview's loss); tessellation at a coarser rate with the frame's
// flatness rule but no hidden-patch pass (its depth buffer cost the demo face's preview 70 ms a
// frame to save 17 ms of BVH build; the length rule alone gave the demo shot's floor twice the
// triangles), and one mesh for the whole shot: diced once with the finest of the plans of frames
// spread over the shot, each frame only moving its vertices onto its own surfaces (FrameRenderer;
// so a frame's preview depends on the shot alone, not on the frames rendered before it); no
// motion blur and no motion AOV (each would evaluate the shot, and so rebuild an animated face,
// once more per frame).
#pragma once
#include "render/emitter.h"
#include "render/irradiance_sh.h"
#include "scene/shot.h"
#include <optional>
#include <vector>

namespace kao {

// The preview's tessellation edge length in pixels when the shot's is finer.
constexpr double kPreviewDicingRatePx = 3.0;
// The frames, spread over the shot's range, whose plans make the preview's one mesh for the shot.
constexpr int kPreviewPlanFrames = 9;

// `settings` for the fast preview: samples 1, the rate at least kPreviewDicingRatePx.
void make_preview_fast(RenderSettings& settings);

// The preview's stand-in for each of `emitters` that escaping rays see: its irradiance; nullopt
// for the others, sampled with their shadow rays as in the full render.
std::vector<std::optional<IrradianceSH>> preview_irradiance(const std::vector<const Emitter*>& emitters);

}  // namespace kao
