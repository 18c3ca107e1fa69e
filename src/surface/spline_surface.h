// SplineSurface: the face surface as a tensor product of two QuarticSplines [S3, docs/ARCHITECTURE]
// (u around the head, periodic; w from the crown down, open): a grid of control points whose
// Bezier extraction is a network of bi-quartic patches joined C2 across every border.
#pragma once
#include "surface/biquartic_patch.h"
#include "surface/quartic_spline.h"
#include <functional>
#include <vector>

namespace kao {

class SplineSurface {
public:
    SplineSurface() : SplineSurface(QuarticSpline({0.0, 1.0}, false), QuarticSpline({0.0, 1.0}, false)) {}
    SplineSurface(QuarticSpline u, QuarticSpline w);  // all control points at the origin
    SplineSurface(QuarticSpline u, QuarticSpline w, std::vector<Vec3d> control);

    const QuarticSpline& u() const { return u_; }
    const QuarticSpline& w() const { return w_; }
    int nu() const { return u_.control_count(); }
    int nw() const { return w_.control_count(); }
    Vec3d& control(int i, int j) { return control_[size_t(i) + size_t(nu()) * size_t(j)]; }
    const Vec3d& control(int i, int j) const { return control_[size_t(i) + size_t(nu()) * size_t(j)]; }
    const std::vector<Vec3d>& controls() const { return control_; }

    // The 25 control points acting at (u, w) and their weights (sum 1).
    struct Support {
        int i[5], j[5];
        double wu[5], ww[5];
    };
    Support support(double u, double w) const;
    Vec3d evaluate(double u, double w) const;

    // The Bezier patches, span (ku, kw) at index ku + spans_u * kw. Borders shared by two patches
    // hold bit-identical control points (copied from one side), so the network joins them exactly.
    std::vector<BiquarticPatch> patches() const;
    // One span's patch as extracted (its borders not yet shared with its neighbours).
    BiquarticPatch patch(int ku, int kw) const;
    // The same surface over finer knots (exact: knot insertion).
    SplineSurface refined(const QuarticSpline& fine_u, const QuarticSpline& fine_w) const;
    // The same with the refinement maps already computed (u().refinement(fine_u), ...): they
    // depend on the knots only, so a surface rebuilt every frame computes them once.
    SplineSurface refined(const QuarticSpline& fine_u, const QuarticSpline& fine_w,
                          const std::vector<QuarticSpline::Row>& rows_u, const std::vector<QuarticSpline::Row>& rows_w) const;

private:
    QuarticSpline u_, w_;
    std::vector<Vec3d> control_;
};

// Makes the borders of a grid of extracted patches (span (ku, kw) at ku + su * kw) bit-identical:
// each patch takes its u = 0 column from its left neighbour and its w = 0 row from the one above.
// `open_above(ku, kw)`, if given, marks the border between (ku, kw - 1) and (ku, kw) as an open
// seam [S3.4]: both sides keep their own curve, and only the seam's end corners are shared.
void share_grid_borders(std::vector<BiquarticPatch>& grid, int su, int sw, bool periodic_u,
                        const std::function<bool(int, int)>& open_above = {});

}  // namespace kao
