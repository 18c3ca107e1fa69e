// Test support for cameras read from files (glTF, .chan): what a camera state renders, measured
// through the film camera's own rays.
#pragma once
#include "scene/camera_path.h"
#include "scene/shot.h"

namespace kao::test {

// The angle in degrees between the rays through the middles of the frame's top and bottom edges.
double rendered_vertical_fov_deg(const CameraState& state, const Format& format);

}  // namespace kao::test
