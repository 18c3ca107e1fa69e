// Continuity measures: both sides of each shared border evaluated at the same border points.
#include "surface/continuity.h"
#include <algorithm>
#include <cmath>

namespace kao {

namespace {

// The curvature vector of the curve across the border, on one side: the curve runs along the
// parameter that is not the border's, whichever way its derivatives point.
Vec3d cross_curvature(const BiquarticPatch& p, PatchEdge e, const Vec2d& uw) {
    const PatchSample s = p.sample(uw.x, uw.y);
    const bool across_u = e == PatchEdge::U0 || e == PatchEdge::U1;
    const Vec3d d1 = across_u ? s.pu : s.pw, d2 = across_u ? s.puu : s.pww;
    const double len2 = d1.length2();
    if (len2 <= 0) return Vec3d(0.0);
    const Vec3d t = d1 / std::sqrt(len2);
    return (d2 - t * d2.dot(t)) / len2;
}

}  // namespace

ContinuityMeasure measure_continuity(const PatchNetwork& net, double length_scale, const std::vector<EdgeRef>& g1_edges,
                                     int samples) {
    ContinuityMeasure m;
    std::vector<char> g1(net.borders().size(), 0);
    for (const EdgeRef& e : g1_edges) g1[net.border_of(e.patch, e.edge)] = 1;
    for (size_t bi = 0; bi < net.borders().size(); ++bi) {
        const Border& b = net.borders()[bi];
        if (!b.shared) continue;
        ++(g1[bi] ? m.g1_borders : m.shared_borders);
        const BiquarticPatch &pa = net.patch(b.sides[0].patch), &pb = net.patch(b.sides[1].patch);
        for (int k = 0; k < samples; ++k) {
            const double t = (k + 0.5) / samples;
            const Vec2d ua = edge_parameter(b.sides[0].edge, t);
            const Vec2d ub = edge_parameter(b.sides[1].edge, b.reversed ? 1 - t : t);
            m.max_position_gap = std::max(m.max_position_gap, (pa.evaluate(ua.x, ua.y) - pb.evaluate(ub.x, ub.y)).length());
            const double c = std::clamp(std::abs(pa.normal(ua.x, ua.y).dot(pb.normal(ub.x, ub.y))), -1.0, 1.0);
            double& tangent_gap = g1[bi] ? m.max_g1_tangent_gap : m.max_tangent_gap;
            tangent_gap = std::max(tangent_gap, std::acos(c));
            if (g1[bi]) continue;  // curvature free
            const Vec3d ka = cross_curvature(pa, b.sides[0].edge, ua), kb = cross_curvature(pb, b.sides[1].edge, ub);
            const double scale = std::max({ka.length(), kb.length(), 1.0 / length_scale});
            m.max_curvature_gap = std::max(m.max_curvature_gap, (ka - kb).length() / scale);
        }
    }
    return m;
}

}  // namespace kao
