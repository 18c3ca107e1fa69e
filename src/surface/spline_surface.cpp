// SplineSurface: evaluation, Bezier extraction into patches, refinement.
#include "surface/spline_surface.h"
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

std::vector<BiquarticPatch> SplineSurface::patches() const {
    const int su = u_.spans(), sw = w_.spans();
    std::vector<BiquarticPatch> out(size_t(su) * size_t(sw));
    for (int kw = 0; kw < sw; ++kw) {
        const std::vector<double>& ew = w_.extraction(kw);
        for (int ku = 0; ku < su; ++ku) {
            const std::vector<double>& eu = u_.extraction(ku);
            Vec3d tmp[5][5];  // [r in u][b over w's active points]
            for (int r = 0; r < 5; ++r)
                for (int b = 0; b < 5; ++b) {
                    tmp[r][b] = Vec3d(0.0);
                    for (int a = 0; a < 5; ++a)
                        if (eu[size_t(5 * r + a)] != 0.0) tmp[r][b] += control(u_.active(ku, a), w_.active(kw, b)) * eu[size_t(5 * r + a)];
                }
            BiquarticPatch& p = out[size_t(ku) + size_t(su) * size_t(kw)];
            for (int r = 0; r < 5; ++r)
                for (int s = 0; s < 5; ++s) {
                    Vec3d v(0.0);
                    for (int b = 0; b < 5; ++b)
                        if (ew[size_t(5 * s + b)] != 0.0) v += tmp[r][b] * ew[size_t(5 * s + b)];
                    p.cp(r, s) = v;
                }
        }
    }
    // Shared borders bit-identical: each patch takes its u = 0 column from its left neighbour and
    // its w = 0 row from the one above (the exact values differ from its own only by rounding).
    for (int kw = 0; kw < sw; ++kw)
        for (int ku = 1; ku <= su; ++ku) {
            if (ku == su && !u_.periodic()) break;
            const BiquarticPatch& left = out[size_t(ku - 1) + size_t(su) * size_t(kw)];
            BiquarticPatch& right = out[size_t(ku % su) + size_t(su) * size_t(kw)];
            for (int s = 0; s < 5; ++s) right.cp(0, s) = left.cp(4, s);
        }
    for (int kw = 1; kw < sw; ++kw)
        for (int ku = 0; ku < su; ++ku) {
            const BiquarticPatch& up = out[size_t(ku) + size_t(su) * size_t(kw - 1)];
            BiquarticPatch& down = out[size_t(ku) + size_t(su) * size_t(kw)];
            for (int r = 0; r < 5; ++r) down.cp(r, 0) = up.cp(r, 4);
        }
    return out;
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
