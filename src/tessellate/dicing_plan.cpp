// The dicing plan: each border's count from its owner side's curve, each patch's inner grid from
// its borders, its middle iso-curves and the flatness rule; plan_dicing is a memo that keeps nothing.
#include "tessellate/dicing_plan.h"
#include "tessellate/edge_factor.h"
#include "tessellate/flatness.h"
#include "tessellate/patch_visibility.h"
#include <tbb/parallel_for.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <tuple>

namespace kao {

namespace {

// The flatness rule's inner-grid counts for a patch ({0, 0}: no bound, as flat_factor).
std::pair<int, int> flat_grid_counts(const BiquarticPatch& patch, const NormalTurn& turn, const DicingCamera& cam,
                                     const DicingRate& rate, bool hidden) {
    if (rate.flatness_px <= 0) return {0, 0};
    const double px_per_unit = pixels_per_unit_bound(patch.net().data(), patch.net().size(), cam);
    if (px_per_unit <= 0) return {0, 0};
    const double scale = hidden ? rate.offscreen_scale : 1.0;
    PatchBend bend = patch_bend(patch);
    bend.uu *= px_per_unit;
    bend.uw *= px_per_unit;
    bend.ww *= px_per_unit;
    const auto [nu, nw] = flat_grid(bend, rate.flatness_px * scale);
    const double per_segment = rate.max_normal_turn * scale;
    return {std::max(nu, int(std::ceil(turn.u / per_segment - 1e-9))),
            std::max(nw, int(std::ceil(turn.w / per_segment - 1e-9)))};
}

bool same_bits(const BiquarticPatch::Net& a, const BiquarticPatch::Net& b) {
    return std::memcmp(a.data(), b.data(), sizeof(BiquarticPatch::Net)) == 0;
}

bool same_camera(const DicingCamera& a, const DicingCamera& b) {
    return a.world_to_camera == b.world_to_camera && a.focal_px == b.focal_px && a.pixel_aspect == b.pixel_aspect &&
           a.width == b.width && a.height == b.height && a.near == b.near;
}

bool same_rate(const DicingRate& a, const DicingRate& b) {
    return a.pixels == b.pixels && a.offscreen_scale == b.offscreen_scale && a.max_segments == b.max_segments &&
           a.flatness_px == b.flatness_px && a.max_normal_turn == b.max_normal_turn && a.coarser_hidden == b.coarser_hidden;
}

}  // namespace

std::vector<PatchDicing> plan_dicing(const PatchNetwork& net, const DicingCamera& cam, const DicingRate& rate) {
    return DicingMemo(cam, rate).plan(net);
}

void take_finer(std::vector<PatchDicing>& plan, const std::vector<PatchDicing>& other) {
    if (plan.size() != other.size()) throw std::invalid_argument("take_finer: plans of different networks");
    for (size_t p = 0; p < plan.size(); ++p) {
        for (int e = 0; e < 4; ++e) plan[p].edge[e] = std::max(plan[p].edge[e], other[p].edge[e]);
        plan[p].nu = std::max(plan[p].nu, other[p].nu);
        plan[p].nw = std::max(plan[p].nw, other[p].nw);
    }
}

DicingMemo::DicingMemo(const DicingCamera& camera, const DicingRate& rate) : camera_(camera), rate_(rate) {}

bool DicingMemo::plans_for(const DicingCamera& camera, const DicingRate& rate) const {
    return same_camera(camera_, camera) && same_rate(rate_, rate);
}

// A patch's own counts: its normal's turn (for the flatness rule), the length rule on its middle
// iso-curves, the flatness rule's grid; its border counts are made again as they are asked for.
void DicingMemo::plan_patch(const BiquarticPatch& patch, bool hidden, PatchWork& w) const {
    w.net = patch.net();
    w.known = true;
    w.hidden = hidden;
    w.turn = rate_.flatness_px > 0 ? normal_turn(patch) : NormalTurn{};
    w.mid_u = edge_factor(patch.iso_curve_u(0.5), camera_, rate_, hidden);
    w.mid_w = edge_factor(patch.iso_curve_w(0.5), camera_, rate_, hidden);
    std::tie(w.flat_u, w.flat_w) = flat_grid_counts(patch, w.turn, camera_, rate_, hidden);
    std::fill(std::begin(w.owned), std::end(w.owned), -1);
}

// A border's count is made once, from its own curve (the owner side's control points), the camera
// and the patches beside it, and both patches read it: crack-free by construction.
int DicingMemo::border_count(const PatchNetwork& net, const Border& border, const std::vector<uint8_t>& hidden) {
    if (border.collapsed) return 1;
    const EdgeRef& owner = border.sides[0];
    const int e = int(owner.edge);
    const bool unseen = hidden[owner.patch] && (!border.shared || hidden[border.sides[1].patch]);
    PatchWork& w = work_[owner.patch];
    if (w.owned[e] >= 0 && w.owned_unseen[e] == unseen) return w.owned[e];
    const auto curve = net.patch(owner.patch).edge_curve(owner.edge);
    w.owned[e] = rate_.flatness_px > 0 ? curve_segments(curve, w.turn.edge[e], camera_, rate_, unseen)
                                       : edge_factor(curve, camera_, rate_, unseen);
    w.owned_unseen[e] = unseen;
    return w.owned[e];
}

std::vector<PatchDicing> DicingMemo::plan(const PatchNetwork& net) {
    // Whether the camera sees each patch (for coarser hidden patches): only when the rate asks.
    const std::vector<uint8_t> hidden = rate_.coarser_hidden ? hidden_patches(net, camera_) : std::vector<uint8_t>(net.size(), 0);
    work_.resize(net.size());
    std::vector<uint8_t> planned(net.size(), 0);
    tbb::parallel_for(size_t(0), net.size(), [&](size_t p) {
        PatchWork& w = work_[p];
        const BiquarticPatch& patch = net.patch(uint32_t(p));
        if (w.known && w.hidden == bool(hidden[p]) && same_bits(w.net, patch.net())) return;
        plan_patch(patch, hidden[p], w);
        planned[p] = 1;
    });
    patches_planned_ = size_t(std::count(planned.begin(), planned.end(), 1));
    // Each border has one owner side and each patch edge owns at most one border: the borders
    // write distinct entries.
    const auto& borders = net.borders();
    std::vector<int> factor(borders.size());
    tbb::parallel_for(size_t(0), borders.size(), [&](size_t b) { factor[b] = border_count(net, borders[b], hidden); });
    std::vector<PatchDicing> plan(net.size());
    tbb::parallel_for(size_t(0), net.size(), [&](size_t p) {
        PatchDicing& d = plan[p];
        const PatchWork& w = work_[p];
        for (int e = 0; e < 4; ++e) d.edge[e] = factor[net.border_of(uint32_t(p), PatchEdge(e))];
        d.nu = std::max({2, d.edge[0], d.edge[2], w.mid_u});
        d.nw = std::max({2, d.edge[1], d.edge[3], w.mid_w});
        if (w.flat_u > 0) d.nu = std::max(2, std::min(d.nu, w.flat_u));
        if (w.flat_w > 0) d.nw = std::max(2, std::min(d.nw, w.flat_w));
    });
    return plan;
}

}  // namespace kao
