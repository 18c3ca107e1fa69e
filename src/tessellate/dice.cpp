// Dicing: shared corner and border vertices, per-patch inner grids, and the stitching strips.
#include "tessellate/dice.h"
#include <tbb/parallel_for.h>
#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace kao {

namespace {

const Vec2d kCornerUw[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

// A vertex as one patch sees it: its global index and its (u, w) on that patch.
struct PatchVertex {
    uint32_t index;
    Vec2d uw;
};

// Global vertex numbering: shared corners, then each border's interior vertices, then each
// patch's inner grid.
struct VertexLayout {
    std::vector<uint32_t> border_start;  // first interior vertex of each border
    std::vector<uint32_t> patch_start;   // first inner-grid vertex of each patch
    std::vector<uint32_t> tri_start;     // first triangle of each patch
    std::vector<int> border_factor;
    uint32_t vertex_count = 0, triangle_count = 0;
};

VertexLayout lay_out(const PatchNetwork& net, const std::vector<PatchDicing>& plan) {
    VertexLayout l;
    const auto& borders = net.borders();
    l.border_factor.resize(borders.size());
    for (size_t b = 0; b < borders.size(); ++b)
        l.border_factor[b] = plan[borders[b].sides[0].patch].edge[int(borders[b].sides[0].edge)];
    uint32_t v = net.corner_count();
    l.border_start.resize(borders.size());
    for (size_t b = 0; b < borders.size(); ++b) {
        l.border_start[b] = v;
        v += uint32_t(l.border_factor[b] - 1);
    }
    uint32_t t = 0;
    l.patch_start.resize(net.size());
    l.tri_start.resize(net.size());
    for (size_t p = 0; p < net.size(); ++p) {
        const PatchDicing& d = plan[p];
        l.patch_start[p] = v;
        v += uint32_t((d.nu - 1) * (d.nw - 1));
        l.tri_start[p] = t;
        t += uint32_t(2 * (d.nu - 2) * (d.nw - 2));
        t += uint32_t(d.edge[0] + d.edge[2] + 2 * (d.nu - 1) - 2);
        t += uint32_t(d.edge[1] + d.edge[3] + 2 * (d.nw - 1) - 2);
        for (int e = 0; e < 4; ++e)  // a collapsed border's strip is a fan: one triangle fewer
            t -= borders[net.border_of(uint32_t(p), PatchEdge(e))].collapsed ? 1u : 0u;
    }
    l.vertex_count = v;
    l.triangle_count = t;
    return l;
}

void set_vertex(TriangleMesh& m, uint32_t i, const PatchNetwork& net, uint32_t patch, const Vec2d& uw) {
    const BiquarticPatch& p = net.patch(patch);
    m.positions[i] = to_float(p.evaluate(uw.x, uw.y));
    m.normals[i] = to_float(p.normal(uw.x, uw.y));
    m.vertex_patch[i] = patch;
    m.vertex_uw[i] = Vec2f(float(uw.x), float(uw.y));
}

// The vertices along one edge of patch `p`, in the edge's own direction, with their (u, w).
std::vector<PatchVertex> edge_vertices(const PatchNetwork& net, const VertexLayout& l, uint32_t p,
                                       PatchEdge e) {
    const uint32_t b = net.border_of(p, e);
    const Border& border = net.borders()[b];
    const int n = l.border_factor[b];
    const bool flip = border.shared && border.reversed && border.sides[1].patch == p &&
                      border.sides[1].edge == e;
    auto [c0, c1] = edge_corners(e);
    std::vector<PatchVertex> out(size_t(n) + 1);
    for (int k = 0; k <= n; ++k) {
        uint32_t index;
        if (k == 0) index = net.corner_of(p, c0);
        else if (k == n) index = net.corner_of(p, c1);
        else index = l.border_start[b] + uint32_t(flip ? n - 1 - k : k - 1);
        out[k] = {index, edge_parameter(e, double(k) / n)};
    }
    return out;
}

// Zip a border's vertices to the inner ring's side that faces it, appending triangles.
// `outer` and `inner` run the same direction; params are along that direction in [0, 1].
void stitch(const std::vector<PatchVertex>& outer, const std::vector<PatchVertex>& inner,
            const std::vector<double>& inner_t, bool flip, uint32_t*& tri, Vec2f*& uw) {
    const size_t n = outer.size() - 1, m = inner.size() - 1;
    size_t k = 0, c = 0;
    auto emit = [&](const PatchVertex& a, const PatchVertex& b, const PatchVertex& d) {
        if (a.index == b.index) return;  // the two ends of a collapsed border: no triangle
        const PatchVertex* v[3] = {&a, flip ? &d : &b, flip ? &b : &d};
        for (int i = 0; i < 3; ++i) {
            *tri++ = v[i]->index;
            *uw++ = Vec2f(float(v[i]->uw.x), float(v[i]->uw.y));
        }
    };
    while (k < n || c < m) {
        const double next_outer = k < n ? double(k + 1) / double(n) : 2.0;
        const double next_inner = c < m ? inner_t[c + 1] : 2.0;
        if (next_outer <= next_inner) {
            emit(outer[k], outer[k + 1], inner[c]);
            ++k;
        } else {
            emit(outer[k], inner[c + 1], inner[c]);
            ++c;
        }
    }
}

void dice_patch(const PatchNetwork& net, const VertexLayout& l, const PatchDicing& d, uint32_t p,
                TriangleMesh& m) {
    const BiquarticPatch& patch = net.patch(p);
    const int nu = d.nu, nw = d.nw;
    auto inner_index = [&](int i, int j) { return l.patch_start[p] + uint32_t((i - 1) + (nu - 1) * (j - 1)); };
    auto inner_uw = [&](int i, int j) { return Vec2d(double(i) / nu, double(j) / nw); };
    {
        std::vector<double> us(static_cast<size_t>(nu - 1)), ws(static_cast<size_t>(nw - 1));
        for (int i = 1; i < nu; ++i) us[i - 1] = double(i) / nu;
        for (int j = 1; j < nw; ++j) ws[j - 1] = double(j) / nw;
        std::vector<Vec3d> pts(us.size() * ws.size()), nrm(us.size() * ws.size());
        patch.evaluate_grid(us.data(), nu - 1, ws.data(), nw - 1, pts.data(), nrm.data());
        const uint32_t first_vertex = inner_index(1, 1);
        for (size_t k = 0; k < pts.size(); ++k) {
            m.positions[first_vertex + k] = to_float(pts[k]);
            m.normals[first_vertex + k] = to_float(nrm[k]);
            m.vertex_patch[first_vertex + k] = p;
            m.vertex_uw[first_vertex + k] = Vec2f(float(us[k % us.size()]), float(ws[k / us.size()]));
        }
    }

    uint32_t* tri = m.indices.data() + 3 * size_t(l.tri_start[p]);
    Vec2f* uw = m.corner_uw.data() + 3 * size_t(l.tri_start[p]);
    uint32_t* first = tri;
    uint8_t* quad = m.quad_start.data() + l.tri_start[p];
    // Inner grid, counter-clockwise in (u, w) so the winding agrees with Pu x Pw; each cell's two
    // triangles are a quad pair (TriangleMesh::quad_start).
    for (int j = 1; j + 1 < nw; ++j) {
        for (int i = 1; i + 1 < nu; ++i) {
            *quad++ = 1;
            *quad++ = 0;
            const int q[6][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j}, {i + 1, j + 1}, {i, j + 1}};
            for (const auto& v : q) {
                *tri++ = inner_index(v[0], v[1]);
                const Vec2d t = inner_uw(v[0], v[1]);
                *uw++ = Vec2f(float(t.x), float(t.y));
            }
        }
    }
    // The four strips between the borders and the inner ring. Interior on the left of the
    // edge's direction (W0, U1) keeps the winding; on the right (W1, U0) flips it.
    for (int e = 0; e < 4; ++e) {
        const bool along_u = e == 0 || e == 2;
        const int count = along_u ? nu - 1 : nw - 1;
        const int fixed = e == 0 ? 1 : e == 1 ? nu - 1 : e == 2 ? nw - 1 : 1;
        std::vector<PatchVertex> inner(static_cast<size_t>(count));
        std::vector<double> inner_t(static_cast<size_t>(count));
        for (int s = 1; s <= count; ++s) {
            const int i = along_u ? s : fixed, j = along_u ? fixed : s;
            inner[s - 1] = {inner_index(i, j), inner_uw(i, j)};
            inner_t[s - 1] = along_u ? double(i) / nu : double(j) / nw;
        }
        stitch(edge_vertices(net, l, p, PatchEdge(e)), inner, inner_t, e >= 2, tri, uw);
    }
    const size_t written = size_t(tri - first) / 3;
    const size_t expected = (p + 1 < l.tri_start.size() ? l.tri_start[p + 1] : l.triangle_count) - l.tri_start[p];
    if (written != expected) throw std::logic_error("dice: patch " + std::to_string(p) + " triangle count");
    std::fill_n(m.triangle_patch.begin() + l.tri_start[p], written, p);
}

}  // namespace

TriangleMesh dice(const PatchNetwork& net, const std::vector<PatchDicing>& plan) {
    const VertexLayout l = lay_out(net, plan);
    TriangleMesh m;
    m.positions.resize(l.vertex_count);
    m.normals.resize(l.vertex_count);
    m.vertex_patch.resize(l.vertex_count);
    m.vertex_uw.resize(l.vertex_count);
    m.indices.resize(3 * size_t(l.triangle_count));
    m.corner_uw.resize(3 * size_t(l.triangle_count));
    m.triangle_patch.resize(l.triangle_count);
    m.quad_start.assign(l.triangle_count, 0);
    m.inner_grids.resize(net.size());
    for (uint32_t p = 0; p < net.size(); ++p) m.inner_grids[p] = {p, l.patch_start[p], plan[p].nu, plan[p].nw};

    for (uint32_t c = 0; c < net.corner_count(); ++c) {
        auto [p, k] = net.corner_owner(c);
        set_vertex(m, c, net, p, kCornerUw[k]);
    }
    const auto& borders = net.borders();
    tbb::parallel_for(size_t(0), borders.size(), [&](size_t b) {
        const EdgeRef& owner = borders[b].sides[0];
        const int n = l.border_factor[b];
        for (int k = 1; k < n; ++k)
            set_vertex(m, l.border_start[b] + uint32_t(k - 1), net, owner.patch,
                       edge_parameter(owner.edge, double(k) / n));
    });
    tbb::parallel_for(size_t(0), net.size(), [&](size_t p) { dice_patch(net, l, plan[p], uint32_t(p), m); });
    return m;
}

}  // namespace kao
