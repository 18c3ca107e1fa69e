// BiquarticPatch: one bi-quartic tensor-product Bézier patch, the surface element of the face
// model [S3]. A 5x5 control net in double precision; u runs along the net's first index, w along
// the second (the paper's U and W). Bicubic inputs are accepted by exact degree elevation [S3.5].
#pragma once
#include "base/math.h"
#include <array>
#include <utility>

namespace kao {

// Position and partial derivatives at one (u, w).
struct PatchSample {
    Vec3d p, pu, pw, puu, puw, pww;
};

// The four borders of a patch, each parameterised in increasing u or w:
// 0: w = 0, 1: u = 1, 2: w = 1, 3: u = 0.
enum class PatchEdge : int { W0 = 0, U1 = 1, W1 = 2, U0 = 3 };

class BiquarticPatch {
public:
    static constexpr int kOrder = 5;  // control points per direction
    using Net = std::array<Vec3d, 25>;

    BiquarticPatch() = default;
    explicit BiquarticPatch(const Net& net) : net_(net) {}

    // Exact degree elevation of a bicubic 4x4 net (index i + 4*j, i along u): the same surface.
    static BiquarticPatch from_bicubic(const std::array<Vec3d, 16>& net);

    Vec3d& cp(int i, int j) { return net_[i + kOrder * j]; }
    const Vec3d& cp(int i, int j) const { return net_[i + kOrder * j]; }
    const Net& net() const { return net_; }

    Vec3d evaluate(double u, double w) const;
    PatchSample sample(double u, double w) const;
    // The first derivatives alone (Pu, Pw): what a normal needs, without sample's second ones.
    std::pair<Vec3d, Vec3d> tangents(double u, double w) const;
    // Unit normal Pu x Pw; at a degenerate point (a collapsed edge) the limit from the interior.
    Vec3d normal(double u, double w) const;

    // Points and unit normals over the grid u[i] x w[j] (index i + nu * j): the tensor structure
    // shares each row's w-basis work, several times cheaper than evaluating point by point.
    void evaluate_grid(const double* u, int nu, const double* w, int nw, Vec3d* points, Vec3d* normals) const;

    // de Casteljau subdivision at any parameter: the two halves reproduce the surface exactly.
    std::pair<BiquarticPatch, BiquarticPatch> split_u(double t) const;
    std::pair<BiquarticPatch, BiquarticPatch> split_w(double t) const;
    // The sub-patch over [u0,u1] x [w0,w1].
    BiquarticPatch sub_patch(double u0, double u1, double w0, double w1) const;

    // The border's five control points in its own parameter direction.
    std::array<Vec3d, 5> edge_curve(PatchEdge e) const;
    // The iso-curve w = t (control points of a quartic in u), or u = t (a quartic in w).
    std::array<Vec3d, 5> iso_curve_u(double w) const;
    std::array<Vec3d, 5> iso_curve_w(double u) const;

    // Conservative bounds: the convex hull property puts the surface inside its net's box.
    Box3d bounds() const;
    BiquarticPatch transformed(const Mat4d& m) const;

private:
    Net net_{};
};

// A quartic Bézier curve's point at t (de Casteljau: stable, and bit-identical for a given input).
Vec3d evaluate_quartic(const std::array<Vec3d, 5>& c, double t);

}  // namespace kao
