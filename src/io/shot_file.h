// Shot files: the JSON description of one shot, read into a Shot. Every mistake in the file is an
// InputError naming the file, the JSON pointer and what was expected.
#pragma once
#include "io/decoded_photos.h"
#include "io/shot_limits.h"
#include "scene/shot.h"
#include <string>

namespace kao {

constexpr int kShotFileVersion = 1;  // the "kao_shot" value this reader understands

// Reads the shot file at `path` (once: Shot::hash is taken from the same bytes). The format, briefly (all keys checked; unknown keys are errors):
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
// The faces' photos (their silhouettes, for the head fit) are decoded into `photos`, for the
// binding to use again (batch/shot_binding).
Shot load_shot(const std::string& path, DecodedPhotos& photos);
Shot load_shot(const std::string& path);

// A face file as a shot places it (io/face_from_file: read, reconstructed [S4.3], the head
// model fitted with the silhouettes from `photos`, built neutral), at the origin, still. The shot
// file's faces and kao export's one-face shot of a face file are made by it.
FaceInstance load_face_instance(const std::string& face_path, const std::string& id, DecodedPhotos& photos);

}  // namespace kao
