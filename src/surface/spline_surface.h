// SplineSurface: the face surface as a tensor product of two QuarticSplines [S3] (u around the
// head, periodic; w from the crown down, open): a grid of control points whose Bezier extraction
// is a network of bi-quartic patches joined C2 across every border (FACE-SURFACE.md).
#pragma once
#include "surface/biquartic_patch.h"
#include "surface/quartic_spline.h"
#include <vector>

namespace kao {

class SplineSurface {
public:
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

}  // namespace kao
