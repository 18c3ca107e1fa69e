// Border and corner topology of a PatchNetwork, found from coinciding control points.
#include "surface/patch_network.h"
#include <algorithm>
#include <numeric>

namespace kao {

std::pair<int, int> edge_corners(PatchEdge e) {
    switch (e) {
        case PatchEdge::W0: return {0, 1};
        case PatchEdge::U1: return {1, 2};
        case PatchEdge::W1: return {3, 2};
        case PatchEdge::U0: return {0, 3};
    }
    return {0, 1};
}

Vec2d edge_parameter(PatchEdge e, double t) {
    switch (e) {
        case PatchEdge::W0: return {t, 0.0};
        case PatchEdge::U1: return {1.0, t};
        case PatchEdge::W1: return {t, 1.0};
        case PatchEdge::U0: return {0.0, t};
    }
    return {t, 0.0};
}

PatchNetwork::PatchNetwork(std::vector<BiquarticPatch> patches, double tolerance)
    : patches_(std::move(patches)) {
    find_borders(tolerance);
    find_corners();
}

void PatchNetwork::find_borders(double tolerance) {
    Box3d all;
    for (const auto& p : patches_) all.extendBy(p.bounds());
    const double tol = tolerance * std::max(1.0, all.isEmpty() ? 1.0 : (all.max - all.min).length());

    struct Candidate {
        double key;  // x of the middle control point: a cheap sort key for the neighbour search
        uint32_t edge;  // 4 * patch + edge
    };
    const uint32_t n_edges = uint32_t(4 * patches_.size());
    std::vector<Candidate> cands(n_edges);
    std::vector<std::array<Vec3d, 5>> curves(n_edges);
    for (uint32_t k = 0; k < n_edges; ++k) {
        curves[k] = patches_[k / 4].edge_curve(PatchEdge(k % 4));
        cands[k] = {curves[k][2].x, k};
    }
    std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
        return a.key < b.key || (a.key == b.key && a.edge < b.edge);
    });
    auto same = [&](uint32_t a, uint32_t b, bool rev) {
        for (int i = 0; i < 5; ++i)
            if ((curves[a][i] - curves[b][rev ? 4 - i : i]).length() > tol) return false;
        return true;
    };

    auto collapsed = [&](uint32_t e) {
        for (int i = 1; i < 5; ++i)
            if ((curves[e][i] - curves[e][0]).length() > tol) return false;
        return true;
    };
    edge_border_.assign(n_edges, UINT32_MAX);
    for (size_t ci = 0; ci < cands.size(); ++ci) {
        const uint32_t a = cands[ci].edge;
        if (edge_border_[a] != UINT32_MAX) continue;
        Border border;
        border.sides[0] = {a / 4, PatchEdge(a % 4)};
        if (collapsed(a)) {
            border.collapsed = true;
            edge_border_[a] = uint32_t(borders_.size());
            borders_.push_back(border);
            continue;
        }
        for (size_t cj = ci + 1; cj < cands.size() && cands[cj].key - cands[ci].key <= tol; ++cj) {
            const uint32_t b = cands[cj].edge;
            if (edge_border_[b] != UINT32_MAX || b / 4 == a / 4 || collapsed(b)) continue;
            const bool fwd = same(a, b, false), rev = !fwd && same(a, b, true);
            if (!fwd && !rev) continue;
            border.sides[1] = {b / 4, PatchEdge(b % 4)};
            border.shared = true;
            border.reversed = rev;
            edge_border_[b] = uint32_t(borders_.size());
            break;
        }
        edge_border_[a] = uint32_t(borders_.size());
        borders_.push_back(border);
    }
}

void PatchNetwork::find_corners() {
    // Union-find over (patch, corner): a shared border ties the corners at its two ends.
    const uint32_t n = uint32_t(4 * patches_.size());
    std::vector<uint32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    auto unite = [&](uint32_t a, uint32_t b) {
        a = find(a);
        b = find(b);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
    };
    for (const Border& b : borders_) {
        if (b.collapsed) {
            auto [c0, c1] = edge_corners(b.sides[0].edge);
            unite(4 * b.sides[0].patch + c0, 4 * b.sides[0].patch + c1);
            continue;
        }
        if (!b.shared) continue;
        auto [a0, a1] = edge_corners(b.sides[0].edge);
        auto [b0, b1] = edge_corners(b.sides[1].edge);
        if (b.reversed) std::swap(b0, b1);
        unite(4 * b.sides[0].patch + a0, 4 * b.sides[1].patch + b0);
        unite(4 * b.sides[0].patch + a1, 4 * b.sides[1].patch + b1);
    }
    corner_id_.assign(n, UINT32_MAX);
    std::vector<uint32_t> root_id(n, UINT32_MAX);
    for (uint32_t k = 0; k < n; ++k) {
        const uint32_t r = find(k);
        if (root_id[r] == UINT32_MAX) {
            root_id[r] = corner_count_++;
            corner_owner_.push_back({r / 4, int(r % 4)});
        }
        corner_id_[k] = root_id[r];
    }
}

bool same_topology(const PatchNetwork& a, const PatchNetwork& b) {
    // Border order and owner sides follow the geometry (find_borders sorts by position), so each
    // of a's borders is looked up in b by its first side; equal counts then make it one to one.
    if (a.size() != b.size() || a.borders().size() != b.borders().size()) return false;
    const auto same_side = [](const EdgeRef& x, const EdgeRef& y) { return x.patch == y.patch && x.edge == y.edge; };
    for (const Border& x : a.borders()) {
        const Border& y = b.borders()[b.border_of(x.sides[0].patch, x.sides[0].edge)];
        if (x.shared != y.shared || x.collapsed != y.collapsed) return false;
        if (!x.shared) continue;
        const bool same_order = same_side(x.sides[0], y.sides[0]) && same_side(x.sides[1], y.sides[1]);
        const bool swapped = same_side(x.sides[0], y.sides[1]) && same_side(x.sides[1], y.sides[0]);
        if ((!same_order && !swapped) || x.reversed != y.reversed) return false;
    }
    return true;
}

}  // namespace kao
