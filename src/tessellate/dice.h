// Adaptive, crack-free dicing of a patch network for one camera. Each border gets a segment count
// from its own curve (edge_factor) and its vertices are made once and shared by both patches; each
// patch gets an inner grid at its own rate, stitched to its four borders' vertices. No cracks and
// no T-junctions by construction (tests/tessellate prove it with rays at the borders).
#pragma once
#include "surface/patch_network.h"
#include "tessellate/dicing_camera.h"
#include "tessellate/triangle_mesh.h"

namespace kao {

// Segment counts chosen for one patch: its four borders (PatchEdge order) and its inner grid.
struct PatchDicing {
    int edge[4];
    int nu, nw;  // inner grid segments in u and w (at least 2, so there is an inner ring)
};

// The segment counts for every patch of the network (border counts agree across shared borders).
std::vector<PatchDicing> plan_dicing(const PatchNetwork& network, const DicingCamera& camera,
                                     const DicingRate& rate);

// `plan` made at least as fine as `other` everywhere, count by count: the plans of one topology
// (same_topology) for several cameras or times, so that one mesh serves them all. Still
// crack-free: both sides of a border hold the same count in each plan, so in their maximum too.
void take_finer(std::vector<PatchDicing>& plan, const std::vector<PatchDicing>& other);

TriangleMesh dice(const PatchNetwork& network, const std::vector<PatchDicing>& plan);

inline TriangleMesh dice(const PatchNetwork& network, const DicingCamera& camera, const DicingRate& rate) {
    return dice(network, plan_dicing(network, camera, rate));
}

}  // namespace kao
