// Edge factor: how many segments a quartic curve on the surface gets, from that curve alone and
// the camera (DiagSplit-style). Two patches sharing a border pass it the same control points, so
// they agree on its factor: the first half of crack-free tessellation.
#pragma once
#include "tessellate/dicing_camera.h"
#include <array>

namespace kao {

// The length rule: segments so that each is about `rate.pixels` long on screen (at least 1);
// `rate.offscreen_scale` times longer off-screen, behind the camera, or when `hidden`.
int edge_factor(const std::array<Vec3d, 5>& curve, const DicingCamera& camera, const DicingRate& rate,
                bool hidden = false);

// The length rule lowered (never raised) by the flatness rule when rate.flatness_px > 0: as few
// segments as keep the chords within flatness_px of the curve on screen and the normal's turn
// along the curve (`normal_turn`, radians) within rate.max_normal_turn per segment. `hidden`
// multiplies the rate, the tolerance and the turn by rate.offscreen_scale.
int curve_segments(const std::array<Vec3d, 5>& curve, double normal_turn, const DicingCamera& camera,
                   const DicingRate& rate, bool hidden);

// The flatness rule's count alone (0 when it gives no bound: the rule off, or part of the curve
// not in front of the camera); `scale` multiplies its tolerance and turn.
int flat_factor(const std::array<Vec3d, 5>& curve, double normal_turn, const DicingCamera& camera,
                const DicingRate& rate, double scale);

}  // namespace kao
