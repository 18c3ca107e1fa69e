// Reference heat maps (kao build --inspect DIR --reference-mesh MESH): the built skin seen from the
// front and from the side (the side photo's), coloured by its signed distance to the reference mesh
// as a fraction of the face width (shaders/distance_heat: white on it, red outside, blue inside,
// saturated at +-0.06; magenta: nothing within 0.25), with the colour scale as a bar along the
// bottom, ticks every 0.02 and a longer one at 0 (reference_heat_front.png, reference_heat_side.png).
#pragma once
#include "face/face_surface.h"
#include "scene/shot.h"
#include <string>

namespace kao {

void write_reference_heat(const std::string& dir, const FaceInstance& face, const FaceSurface& surface,
                          const std::string& reference_mesh);

}  // namespace kao
