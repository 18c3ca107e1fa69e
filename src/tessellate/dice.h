// Adaptive, crack-free dicing of a patch network for one camera. Each border gets a segment count
// from its own curve (tessellate/dicing_plan) and its vertices are made once and shared by both
// patches; each patch gets an inner grid at its own rate, stitched to its four borders' vertices.
// No cracks and no T-junctions by construction (tests/tessellate prove it with rays at the borders).
#pragma once
#include "surface/patch_network.h"
#include "tessellate/dicing_camera.h"
#include "tessellate/dicing_plan.h"
#include "tessellate/triangle_mesh.h"

namespace kao {

// The mesh of `plan` (plan_dicing's, or any plan whose shared borders agree).
TriangleMesh dice(const PatchNetwork& network, const std::vector<PatchDicing>& plan);

inline TriangleMesh dice(const PatchNetwork& network, const DicingCamera& camera, const DicingRate& rate) {
    return dice(network, plan_dicing(network, camera, rate));
}

}  // namespace kao
