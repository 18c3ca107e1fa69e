// Edge factor: how many segments a quartic curve on the surface gets, from that curve alone and
// the camera (DiagSplit-style). Two patches sharing a border pass it the same control points, so
// they agree on its factor: the first half of crack-free tessellation.
#pragma once
#include "tessellate/dicing_camera.h"
#include <array>

namespace kao {

// Segments for the curve so that each is about `rate.pixels` long on screen (at least 1).
int edge_factor(const std::array<Vec3d, 5>& curve, const DicingCamera& camera, const DicingRate& rate);

}  // namespace kao
