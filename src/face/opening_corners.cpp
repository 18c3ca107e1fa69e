// The openings' corners: straightening the corners' lines, turning the margins, the G1 borders.
#include "face/opening_corners.h"
#include "surface/bernstein.h"
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace kao {

namespace {

constexpr double kEps = 1e-9;
// A margin turns at most this far from its C2 direction (tan of the angle): 2 is 63 degrees.
constexpr double kMaxTurn = 2.0;

int break_index(const std::vector<double>& b, double t) {
    for (size_t k = 0; k < b.size(); ++k)
        if (std::abs(b[k] - t) < kEps) return int(k);
    throw std::logic_error("opening corner: not on a knot");
}

// One corner of an opening on the grid: its break in u, the margin patches' span (inside the
// seam), and their control columns at the corner and next to it.
struct Corner {
    int kb, ku, c0, c1;
};

std::array<Corner, 2> corners_of(const OpeningRegion& r, const QuarticSpline& u) {
    const int k0 = break_index(u.breaks(), r.seam_u0), k1 = break_index(u.breaks(), r.seam_u1);
    return {Corner{k0, k0, 0, 1}, Corner{k1, k1 - 1, 4, 3}};
}

// The rows of `a` (a least-change system over the column's controls `js`) that ask the corner
// line's Bezier point r of w-span m, moved, to have no component along `e` away from `target`.
struct LineSystem {
    const QuarticSpline& w;
    double rho;  // the column's weight on the corner line
    std::vector<int> js;
    std::vector<std::vector<double>> coefficients;
    std::vector<double> rhs;

    void ask(int m, int r, const Vec3d& e, double value) {
        std::vector<double> row(3 * js.size(), 0.0);
        for (int a = 0; a < 5; ++a) {
            const size_t col = size_t(std::find(js.begin(), js.end(), w.active(m, a)) - js.begin());
            for (int d = 0; d < 3; ++d) row[3 * col + size_t(d)] += rho * w.extraction(m)[size_t(5 * r + a)] * e[d];
        }
        coefficients.push_back(row);
        rhs.push_back(value);
    }
    std::vector<Vec3d> solve() const {
        Eigen::MatrixXd a(coefficients.size(), 3 * js.size());
        Eigen::VectorXd b(rhs.size());
        for (size_t k = 0; k < coefficients.size(); ++k) {
            for (size_t c = 0; c < coefficients[k].size(); ++c) a(Eigen::Index(k), Eigen::Index(c)) = coefficients[k][c];
            b(Eigen::Index(k)) = rhs[k];
        }
        const Eigen::VectorXd x = a.completeOrthogonalDecomposition().solve(b);
        std::vector<Vec3d> out(js.size());
        for (size_t k = 0; k < js.size(); ++k) out[k] = Vec3d(x(Eigen::Index(3 * k)), x(Eigen::Index(3 * k + 1)), x(Eigen::Index(3 * k + 2)));
        return out;
    }
};

// The reach of a corner line's straightening across it, as a fraction of the seam's length.
constexpr double kStraightenReach = 0.2;

// The control columns that carry a corner line's straightening, and their weights: a smooth bump
// in u over the corner's neighbourhood, so the change spreads evenly instead of standing as a
// groove along the line.
std::vector<std::pair<int, double>> straightening_columns(const QuarticSpline& u, double corner_u, double reach) {
    std::vector<std::pair<int, double>> out;
    for (int i = 0; i < u.control_count(); ++i) {
        const double d = (u.greville(i) - corner_u) / reach;
        if (std::abs(d) < 1) out.push_back({i, (1 - d * d) * (1 - d * d)});
    }
    return out;
}

// Makes the corner's line (u at break kb) straight over the two w-spans beside the seam, through
// the corner along the two spans' chord: the least change of the control rows acting there,
// spread over the columns around the corner (straightening_columns); the surface stays C2 and
// the corner point stays put. The change is the same on the shared spline and both sides, so
// they still agree wherever they did.
void straighten_corner_line(OpeningSides& o, SplineSurface& fine, int kb) {
    const OpeningRegion& r = *o.region;
    const QuarticSpline &su = fine.u(), &sw = fine.w();
    const int sb = break_index(sw.breaks(), r.seam_w), spans[2] = {sb - 1, sb};
    const std::vector<std::pair<int, double>> columns =
        straightening_columns(su, su.breaks()[size_t(kb)], kStraightenReach * (r.seam_u1 - r.seam_u0));
    double rho = 0;  // the columns' weight on the corner line
    for (int a = 0; a < 5; ++a)
        for (const auto& [i, weight] : columns)
            if (su.active(kb, a) == i) rho += weight * su.extraction(kb)[size_t(a)];
    const SplineSurface* sides[2] = {&o.upper, &o.lower};
    std::array<std::array<Vec3d, 5>, 2> q;
    for (int s = 0; s < 2; ++s) {
        const BiquarticPatch p = sides[s]->patch(kb, spans[s]);
        for (int k = 0; k < 5; ++k) q[size_t(s)][size_t(k)] = p.cp(0, k);
    }
    // Along the chord of the two spans: the straight line through the corner nearest the curve.
    const Vec3d corner = q[0][4], t = (q[1][4] - q[0][0]).normalized();
    const Vec3d e1 = t.cross(std::abs(t.x) < 0.9 ? Vec3d(1, 0, 0) : Vec3d(0, 1, 0)).normalized(), e2 = t.cross(e1);
    LineSystem sys{sw, rho, {}, {}, {}};
    for (int m : spans)
        for (int a = 0; a < 5; ++a)
            if (std::find(sys.js.begin(), sys.js.end(), sw.active(m, a)) == sys.js.end()) sys.js.push_back(sw.active(m, a));
    for (int s = 0; s < 2; ++s)
        for (int k = 0; k < 5; ++k)
            for (const Vec3d& e : {e1, e2}) sys.ask(spans[s], k, e, -e.dot(q[size_t(s)][size_t(k)] - corner));
    for (const Vec3d& e : {Vec3d(1, 0, 0), Vec3d(0, 1, 0), Vec3d(0, 0, 1)}) sys.ask(spans[0], 4, e, 0.0);
    const std::vector<Vec3d> x = sys.solve();
    for (const auto& [i, weight] : columns)
        for (size_t k = 0; k < x.size(); ++k)
            for (SplineSurface* s : {&o.upper, &o.lower, &fine}) s->control(i, sys.js[k]) += x[k] * weight;
}

// How far `x` (from the corner) turns off `leg` along the corner's line `t`: x = a leg + b t, b / a.
double turn_toward(const Vec3d& x, const Vec3d& leg, const Vec3d& t) {
    const double ll = leg.dot(leg), lt = leg.dot(t), det = ll - lt * lt;
    if (det <= 0) return 0.0;
    const double a = (x.dot(leg) - lt * x.dot(t)) / det, b = (x.dot(t) * ll - lt * x.dot(leg)) / det;
    return a > 0 ? b / a : 0.0;
}

// Each side's margin at each corner leaves it heading for the end of its first patch, turned from
// the margins' common C2 direction by as much as that end has parted from the other side's: a
// seam whose sides coincide (a closed lid, closed lips) does not turn and stays joined.
void turn_margins(OpeningSides& o) {
    o.turns.clear();
    const int sb = break_index(o.upper.w().breaks(), o.region->seam_w);
    for (const Corner& c : corners_of(*o.region, o.upper.u())) {
        const BiquarticPatch up = o.upper.patch(c.ku, sb - 1), lo = o.lower.patch(c.ku, sb);
        const Vec3d corner = up.cp(c.c0, 4), t = (corner - up.cp(c.c0, 3)).normalized();
        const Vec3d leg = up.cp(c.c1, 4) - corner;
        const Vec3d upper_end = up.cp(4 - c.c0, 4) - corner, lower_end = lo.cp(4 - c.c0, 0) - corner;
        const double mid = turn_toward(0.5 * (upper_end + lower_end), leg, t), limit = kMaxTurn * leg.length();
        const double up_turn = std::clamp(turn_toward(upper_end, leg, t) - mid, -limit, limit);
        const double lo_turn = std::clamp(turn_toward(lower_end, leg, t) - mid, -limit, limit);
        o.turns.push_back({c.ku, sb - 1, false, {c.c1 + 15, c.c1 + 20}, t * up_turn});
        o.turns.push_back({c.ku, sb, true, {c.c1, c.c1 + 5}, t * lo_turn});
    }
}

}  // namespace

void join_corners_g1(std::vector<OpeningSides>& openings, SplineSurface& fine) {
    for (OpeningSides& o : openings) {
        for (const Corner& c : corners_of(*o.region, fine.u())) straighten_corner_line(o, fine, c.kb);
        turn_margins(o);
    }
}

void apply_corner_turns(const std::vector<OpeningSides>& openings, std::vector<BiquarticPatch>& grid, int su) {
    for (const OpeningSides& o : openings)
        for (const CornerTurn& t : o.turns)
            for (int idx : t.index) grid[size_t(t.ku) + size_t(su) * size_t(t.kw)].cp(idx % 5, idx / 5) += t.delta;
}

Vec3d corner_turn_offset(const OpeningSides& o, const SplineSurface& fine, bool lower, double u, double w) {
    Vec3d out(0.0);
    const std::vector<double>&bu = fine.u().breaks(), &bw = fine.w().breaks();
    for (const CornerTurn& t : o.turns) {
        const double u0 = bu[size_t(t.ku)], u1 = bu[size_t(t.ku + 1)], w0 = bw[size_t(t.kw)], w1 = bw[size_t(t.kw + 1)];
        if (t.lower != lower || u < u0 || u > u1 || w < w0 || w > w1) continue;
        const QuarticBasis a = QuarticBasis::at((u - u0) / (u1 - u0)), b = QuarticBasis::at((w - w0) / (w1 - w0));
        for (int idx : t.index) out += t.delta * (a.b[size_t(idx % 5)] * b.b[size_t(idx / 5)]);
    }
    return out;
}

std::vector<EdgeRef> g1_corner_edges(const std::vector<OpeningSides>& openings, const SplineSurface& fine) {
    std::vector<EdgeRef> out;
    const uint32_t su = uint32_t(fine.u().spans());
    for (const OpeningSides& o : openings) {
        const uint32_t sb = uint32_t(break_index(fine.w().breaks(), o.region->seam_w));
        for (const Corner& c : corners_of(*o.region, fine.u())) {
            const PatchEdge e = c.c0 == 0 ? PatchEdge::U0 : PatchEdge::U1;
            out.push_back({uint32_t(c.ku) + su * (sb - 1), e});
            out.push_back({uint32_t(c.ku) + su * sb, e});
        }
    }
    return out;
}

}  // namespace kao
