// Face files (face.json): what a user writes after entering feature points on a front and a side
// photograph [S4.1-S4.2], read here and, for `kao edit`, written back with only its points changed.
// Every mistake is an InputError naming the file, the JSON pointer or the
// landmark, and what was expected: an unknown or missing landmark, a point outside its photo, left
// and right swapped, a photo that cannot be read.
#pragma once
#include "face/face_description.h"
#include "face/landmarks.h"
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

// Whether the landmark table puts `l` on the front photo (`front`) or on a side photo showing `shows`.
bool entered_on(const Landmark& l, bool front, ShownSide shows);

// Whether every landmark a photo shows must be given (a finished face file: every reader) or only
// those placed so far (a face being set up in `kao edit`).
enum class FacePoints { All, AsPlaced };

// The face file's `text`, read from `path` (for messages and relative photo paths), as
// load_face_file reads a file.
FaceDescription read_face_file(const std::string& text, const std::string& path, FacePoints points = FacePoints::All);

// A new face file's text: its two photos (paths as written, relative to the face file's folder)
// with no points yet; the side photo shows the subject's right.
std::string new_face_file_text(const std::string& name, const std::string& front_image, const std::string& side_image);

// `text` (a face file, as read) with each photo's points set to `photos`': a changed
// coordinate's digits replaced where they are, a new point appended after the others, one no
// longer placed removed (which lays that photo's points object out again, its kept arrays as
// they were). Every other byte of the file stays as it was (io/face_file_writer).
std::string face_file_with_points(const std::string& text, const FacePhotos& photos);

}  // namespace kao
