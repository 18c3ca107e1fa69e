// Face files (face.json): what a user writes after entering feature points on a front and a side
// photograph [S4.1-S4.2]. Every mistake is an InputError naming the file, the JSON pointer or the
// landmark, and what was expected: an unknown or missing landmark, a point outside its photo, left
// and right swapped, a photo that cannot be read.
#pragma once
#include "face/face_description.h"
#include <string>

namespace kao {

// The format (unknown keys are errors; paths relative to the face file):
//   kao_face: 1
//   name: "lee"                                            optional
//   photos: {
//     front: {image, color_space?, calibration?: {units_per_pixel, origin_px: [x, y]},
//             points: {"<landmark>": [x_px, y_px], ...}}     origin top-left, y down
//     side:  {image, color_space?, shows: "right" | "left", calibration?, points: {...}}
//   }
//   eyes?:  {radius_per_eye_width, depth_per_radius, model_radius_cm, upper_lid_deg, lower_lid_deg, lid_tuck}
//           (the eyeball: model_radius_cm on the fitted head; the two before it without one)
//   mouth?: {lips_part_deg, lip_tuck}
//   teeth?: {enabled, depth, lip_gap, arch_width, arch_depth, height, thickness}   (x the mouth's
//           width; lip_gap behind the fitted head's inner lips, depth behind sto without one)
//   texture?: {blend, band_patches, regions: [{region | u, w, photo}]}  S4.8, io/face_texture.h
//   global_offsets?: [{control: [i, j], offset_xz: [dx, dz]}]       S3.1, coarse grid
//   local_corrections?: [{control: [i, j], offset: [dx, dy, dz]}]   S3.3, fine grid
// Every landmark the table puts on a photo (landmarks.h; on the side photo: medial ones and the
// shown side's) must be given there, and nowhere else.
FaceDescription load_face_file(const std::string& path);

}  // namespace kao
