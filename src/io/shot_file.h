// Shot files: the JSON description of one shot, read into a Shot. Every mistake in the file is an
// InputError naming the file, the JSON pointer and what was expected.
#pragma once
#include "scene/shot.h"
#include <string>

namespace kao {

constexpr int kShotFileVersion = 1;  // the "kao_shot" value this reader understands
constexpr int kMaxImageSide = 16384;
constexpr int kMaxSamples = 65536;

// Reads the shot file at `path`. The format, briefly (all keys checked; unknown keys are errors):
//   kao_shot: 1                                         required
//   format: {width, height, pixel_aspect?}              required; sides 1..16384
//   fps: 25 | "30000/1001" | [30000, 1001]              required
//   frames: [start, end]                                required, start <= end
//   output: "renders/demo.####.exr"                     relative to the shot file's folder;
//                                                       default "<stem>.####.exr" beside it
//   render: {samples, dicing_rate_px, offscreen_dicing_scale, compression, filter_width_px}
//   surfaces: [{name?, degree: 3|4, patches: [[[x,y,z] x16|25]], transform?, albedo?}]
//       transform: {translate, rotate_deg, scale} (scale, then rotate X,Y,Z, then translate)
//                  or {matrix: 16 numbers, row-major, Imath row vectors, affine}
//   camera: {filmback_mm?, keys: [{frame, position, look_at + roll_deg? | rotation_deg,
//                                  focal_mm?}]}     key frames strictly increase, one aim kind
//           or a match-move's file: {gltf, node?, animation?, start_frame?, filmback_mm?} or
//           {chan, frame_offset?, focal_mm?, filmback_mm?} (io/matchmove_camera.h)
//   light: {direction, color, intensity}, sky: {color, intensity, visible}     optional
//   props: [{gltf, transform?, material?, color_space?}]  glTF props (io/prop_file.h)
Shot load_shot(const std::string& path);

}  // namespace kao
