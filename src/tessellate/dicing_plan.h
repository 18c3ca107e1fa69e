// The dicing plan: how many segments each border and each patch's inner grid of a network get for
// one camera and rate. Each border's count comes from its own curve (edge_factor) and both patches
// read it, so shared borders agree (the first half of crack-free dicing; tessellate/dice makes the
// mesh). A DicingMemo plans one network after another for the same camera and rate (kao edit's
// view while a point is dragged: a move changes some of the face's patches, not all) and works out
// again only the counts whose inputs changed: every count is a function of one patch's control
// points (a border's, of its owner side's), the camera and the rate, so a count whose patch is the
// same to the bit is the same count, and the memo's plan is plan_dicing's to the bit.
#pragma once
#include "surface/patch_network.h"
#include "tessellate/dicing_camera.h"
#include "tessellate/normal_turn.h"
#include <vector>

namespace kao {

// Segment counts chosen for one patch: its four borders (PatchEdge order) and its inner grid.
struct PatchDicing {
    int edge[4];
    int nu, nw;  // inner grid segments in u and w (at least 2, so there is an inner ring)
    bool operator==(const PatchDicing& o) const {
        return edge[0] == o.edge[0] && edge[1] == o.edge[1] && edge[2] == o.edge[2] && edge[3] == o.edge[3] &&
               nu == o.nu && nw == o.nw;
    }
};

// The segment counts for every patch of the network (border counts agree across shared borders).
std::vector<PatchDicing> plan_dicing(const PatchNetwork& network, const DicingCamera& camera,
                                     const DicingRate& rate);

// `plan` made at least as fine as `other` everywhere, count by count: the plans of one topology
// (same_topology) for several cameras or times, so that one mesh serves them all. Still
// crack-free: both sides of a border hold the same count in each plan, so in their maximum too.
void take_finer(std::vector<PatchDicing>& plan, const std::vector<PatchDicing>& other);

class DicingMemo {
public:
    DicingMemo(const DicingCamera& camera, const DicingRate& rate);

    // plan_dicing(network, camera, rate), count for count, keeping from the networks planned
    // before the counts of every patch whose control points (and, with the rate's hidden-patch
    // pass, whose visibility, found again for every network) are the same to the bit.
    std::vector<PatchDicing> plan(const PatchNetwork& network);
    // Whether this memo plans for exactly this camera and rate.
    bool plans_for(const DicingCamera& camera, const DicingRate& rate) const;
    // How many patches the last plan() worked out again (the others' counts were kept).
    size_t patches_planned() const { return patches_planned_; }

private:
    // What a patch's counts depend on besides its borders', as the last network had it.
    struct PatchWork {
        BiquarticPatch::Net net;
        bool known = false;  // planned at least once
        bool hidden = false;
        NormalTurn turn;
        int mid_u = 0, mid_w = 0;    // the length rule on the middle iso-curves
        int flat_u = 0, flat_w = 0;  // the flatness rule's inner grid (0: no bound)
        // Each edge's border count from when this patch owned that border (-1: not yet), with
        // whether the border was unseen from both sides then.
        int owned[4] = {-1, -1, -1, -1};
        bool owned_unseen[4] = {false, false, false, false};
    };
    void plan_patch(const BiquarticPatch& patch, bool hidden, PatchWork& w) const;
    int border_count(const PatchNetwork& network, const Border& border, const std::vector<uint8_t>& hidden);

    DicingCamera camera_;
    DicingRate rate_;
    std::vector<PatchWork> work_;  // per patch of the last network
    size_t patches_planned_ = 0;
};

}  // namespace kao
