// SplineSurface: evaluation, Bezier extraction into patches, refinement.
#include "surface/spline_surface.h"
#include <functional>
#include <stdexcept>

namespace kao {

SplineSurface::SplineSurface(QuarticSpline u, QuarticSpline w)
    : u_(std::move(u)), w_(std::move(w)), control_(size_t(u_.control_count()) * size_t(w_.control_count()), Vec3d(0.0)) {}

SplineSurface::SplineSurface(QuarticSpline u, QuarticSpline w, std::vector<Vec3d> control)
    : u_(std::move(u)), w_(std::move(w)), control_(std::move(control)) {
    if (control_.size() != size_t(nu()) * size_t(nw())) throw std::invalid_argument("SplineSurface: control count");
}

SplineSurface::Support SplineSurface::support(double u, double w) const {
    Support s;
    const int ku = u_.span_of(u), kw = w_.span_of(w);
    u_.basis(u, ku, s.wu);
    w_.basis(w, kw, s.ww);
    for (int a = 0; a < 5; ++a) {
        s.i[a] = u_.active(ku, a);
        s.j[a] = w_.active(kw, a);
    }
    return s;
}

Vec3d SplineSurface::evaluate(double u, double w) const {
    const Support s = support(u, w);
    Vec3d p(0.0);
    for (int b = 0; b < 5; ++b) {
        Vec3d row(0.0);
        for (int a = 0; a < 5; ++a) row += control(s.i[a], s.j[b]) * s.wu[a];
        p += row * s.ww[b];
    }
    return p;
}

BiquarticPatch SplineSurface::patch(int ku, int kw) const {
    const std::vector<double>& eu = u_.extraction(ku);
    const std::vector<double>& ew = w_.extraction(kw);
    const Vec3d* active[5][5];  // [a over u's active points][b over w's]: looked up once, not per product
    for (int a = 0; a < 5; ++a)
        for (int b = 0; b < 5; ++b) active[a][b] = &control(u_.active(ku, a), w_.active(kw, b));
    Vec3d tmp[5][5];  // [r in u][b over w's active points]
    for (int r = 0; r < 5; ++r)
        for (int b = 0; b < 5; ++b) {
            tmp[r][b] = Vec3d(0.0);
            for (int a = 0; a < 5; ++a)
                if (eu[size_t(5 * r + a)] != 0.0) tmp[r][b] += *active[a][b] * eu[size_t(5 * r + a)];
        }
    BiquarticPatch p;
    for (int r = 0; r < 5; ++r)
        for (int s = 0; s < 5; ++s) {
            Vec3d v(0.0);
            for (int b = 0; b < 5; ++b)
                if (ew[size_t(5 * s + b)] != 0.0) v += tmp[r][b] * ew[size_t(5 * s + b)];
            p.cp(r, s) = v;
        }
    return p;
}

std::vector<BiquarticPatch> SplineSurface::patches() const {
    const int su = u_.spans(), sw = w_.spans();
    std::vector<BiquarticPatch> out(size_t(su) * size_t(sw));
    for (int kw = 0; kw < sw; ++kw)
        for (int ku = 0; ku < su; ++ku) out[size_t(ku) + size_t(su) * size_t(kw)] = patch(ku, kw);
    share_grid_borders(out, su, sw, u_.periodic());
    return out;
}

void share_grid_borders(std::vector<BiquarticPatch>& grid, int su, int sw, bool periodic_u,
                        const std::function<bool(int, int)>& open_above) {
    auto at = [&](int ku, int kw) -> BiquarticPatch& { return grid[size_t(ku) + size_t(su) * size_t(kw)]; };
    for (int kw = 0; kw < sw; ++kw)
        for (int ku = 1; ku <= su; ++ku) {
            if (ku == su && !periodic_u) break;
            for (int s = 0; s < 5; ++s) at(ku % su, kw).cp(0, s) = at(ku - 1, kw).cp(4, s);
        }
    for (int kw = 1; kw < sw; ++kw)
        for (int ku = 0; ku < su; ++ku) {
            if (open_above && open_above(ku, kw)) {
                // An open seam keeps its own curve; only the corners that it shares with its
                // neighbours along the row (joined ends) are taken from above.
                const bool left_joined = !open_above((ku + su - 1) % su, kw);
                const bool right_joined = !open_above((ku + 1) % su, kw);
                if (left_joined && (periodic_u || ku > 0)) at(ku, kw).cp(0, 0) = at(ku, kw - 1).cp(0, 4);
                if (right_joined && (periodic_u || ku + 1 < su)) at(ku, kw).cp(4, 0) = at(ku, kw - 1).cp(4, 4);
                continue;
            }
            for (int r = 0; r < 5; ++r) at(ku, kw).cp(r, 0) = at(ku, kw - 1).cp(r, 4);
        }
}

SplineSurface SplineSurface::refined(const QuarticSpline& fu, const QuarticSpline& fw) const {
    return refined(fu, fw, u_.refinement(fu), w_.refinement(fw));
}

SplineSurface SplineSurface::refined(const QuarticSpline& fu, const QuarticSpline& fw,
                                     const std::vector<QuarticSpline::Row>& ru,
                                     const std::vector<QuarticSpline::Row>& rw) const {
    SplineSurface f(fu, fw);
    // Along u first, then w; sums over the exact nonzeros only.
    std::vector<Vec3d> tmp(size_t(fu.control_count()) * size_t(nw()), Vec3d(0.0));
    for (int j = 0; j < nw(); ++j)
        for (int i = 0; i < fu.control_count(); ++i) {
            Vec3d v(0.0);
            for (size_t k = 0; k < ru[size_t(i)].index.size(); ++k) v += control(ru[size_t(i)].index[k], j) * ru[size_t(i)].weight[k];
            tmp[size_t(i) + size_t(fu.control_count()) * size_t(j)] = v;
        }
    for (int j = 0; j < fw.control_count(); ++j)
        for (int i = 0; i < fu.control_count(); ++i) {
            Vec3d v(0.0);
            for (size_t k = 0; k < rw[size_t(j)].index.size(); ++k)
                v += tmp[size_t(i) + size_t(fu.control_count()) * size_t(rw[size_t(j)].index[k])] * rw[size_t(j)].weight[k];
            f.control(i, j) = v;
        }
    return f;
}

}  // namespace kao
