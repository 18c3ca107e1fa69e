// A shot's camera taken from a match-move file: a glTF camera node with its animation, or a Nuke
// .chan file; the shot file's camera object names the file (relative to the shot file):
//   {"gltf": "mm.glb", "node"?: "Camera", "animation"?: "solve", "start_frame"?: 1001, "filmback_mm"?: [w, h]}
//   {"chan": "cam.chan", "frame_offset"?: 0, "focal_mm"?: 35, "filmback_mm"?: [w, h]}
// Conventions (README, "Cameras from a match-move"):
// - glTF time 0 is shot frame `start_frame` (default the shot's first frame): seconds =
//   (frame - start_frame) / fps, evaluated with the file's own interpolation at any frame time.
// - .chan frames are shot frames minus `frame_offset`; rotations are ZXY (Nuke's default);
//   between lines every channel runs on kao's C1 Hermite (exact at each line's frame).
// - Lens: filmback width W = filmback_mm[0] or 36 mm; height H = filmback_mm[1] or W / A, A the
//   format's display aspect. glTF: focal = (W / A) / (2 tan(yfov / 2)), so the rendered vertical
//   field of view is yfov; .chan: focal = H / (2 tan(vfov / 2)) (Nuke's vfov is the vertical
//   aperture's), which is the same when H = W / A.
#pragma once
#include "io/json_document.h"
#include "scene/shot.h"

namespace kao {

// Whether the camera object names a match-move file ("gltf" or "chan").
bool names_camera_file(const JsonField& camera);

// The camera path of such an object, for a shot whose format, rate, frames and path are read.
// Mistakes in the object are InputErrors at its JSON pointers; in the file, naming the file.
CameraPath read_camera_file(const JsonField& camera, const Shot& shot);

}  // namespace kao
