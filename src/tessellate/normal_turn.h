// NormalTurn: how far a patch's normal turns along u, along w and along each border, from a
// 5 x 5 grid of samples at the control points' parameters (i/4, j/4). Shading interpolates the
// corners' normals over a triangle, so a patch that is flat enough on screen but twists still
// needs segments for its normal (DicingRate::max_normal_turn).
#pragma once
#include "surface/biquartic_patch.h"

namespace kao {

struct NormalTurn {
    double u = 0, w = 0;              // radians: the most it turns along one sample row in u / column in w
    double edge[4] = {0, 0, 0, 0};    // radians along each border (PatchEdge order)
};

NormalTurn normal_turn(const BiquarticPatch& patch);

}  // namespace kao
