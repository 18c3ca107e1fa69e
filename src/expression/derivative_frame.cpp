// DerivativeFrame: derivatives from the patch on the chosen side of the node, in the layout's
// parameters (the patch's own derivative divided by its span's length).
#include "expression/derivative_frame.h"
#include "face/face_layout.h"
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace kao {

Vec3d DerivativeFrame::encode(const Vec3d& d) const {
    Eigen::Matrix3d m;
    const Vec3d nl = n * length;
    m << su.x, sw.x, nl.x, su.y, sw.y, nl.y, su.z, sw.z, nl.z;
    const Eigen::Vector3d x = m.partialPivLu().solve(Eigen::Vector3d(d.x, d.y, d.z));
    return Vec3d(x(0), x(1), x(2));
}

namespace {

// The span index starting at (forward) or ending at (backward) the knot t of `breaks`.
int span_at_knot(const std::vector<double>& breaks, double t, bool forward, bool periodic) {
    const int n = int(breaks.size()) - 1;
    int k = int(std::lower_bound(breaks.begin(), breaks.end(), t - 1e-12) - breaks.begin());
    if (k > n) k = n;
    if (forward) return k == n ? (periodic ? 0 : n - 1) : k;
    return k == 0 ? (periodic ? n - 1 : 0) : k - 1;
}

// The frame at local (lu, lw) of span (ku, kw) of `s`: the patch's derivatives over the span's
// lengths are the derivatives in the layout's parameters.
DerivativeFrame frame_on_span(const SplineSurface& s, int ku, int kw, double lu, double lw, double face_width) {
    const auto& bu = s.u().breaks();
    const auto& bw = s.w().breaks();
    const PatchSample ps = s.patch(ku, kw).sample(lu, lw);
    DerivativeFrame f;
    f.su = ps.pu / (bu[size_t(ku + 1)] - bu[size_t(ku)]);
    f.sw = ps.pw / (bw[size_t(kw + 1)] - bw[size_t(kw)]);
    f.n = f.su.cross(f.sw).normalized();
    f.length = face_width > 0 ? face_width : 1.0;
    return f;
}

}  // namespace

DerivativeFrame derivative_frame(const FaceSurface& face, const std::string& landmark, bool forward_u, bool forward_w) {
    const Vec2d uw = face_layout().node.at(landmark);
    const SplineSurface& s = face.fine;
    const auto& bu = s.u().breaks();
    const auto& bw = s.w().breaks();
    const int ku = span_at_knot(bu, uw.x, forward_u, true);
    SeamLandmark seam;
    const bool on_seam = seam_landmark(landmark, seam);
    // On a seam the upper side is the span before the knot line, the lower side the one after.
    const bool fw = on_seam && seam.side != SeamSide::Both ? seam.side == SeamSide::Lower : forward_w;
    const int kw = span_at_knot(bw, uw.y, fw, false);
    // The posed skin's patch over that span; the node is the start of the span after it and the
    // end of the one before.
    return frame_on_span(span_surface(face.openings, s, ku, kw), ku, kw, forward_u ? 0.0 : 1.0, fw ? 0.0 : 1.0,
                         face.face_width);
}

DerivativeFrame control_frame(const FaceSurface& face, int i, int j) {
    // Chords of the global shape's net across (2k + 1) x (2k + 1) control points: their
    // directions are its derivatives' at the scale of k spans, which turn smoothly over the face
    // the same way on every face. The surface's own derivatives at a control point turn by up to
    // 80 degrees between neighbours where the skin creases (the lips' corners): the same (alpha,
    // beta, gamma) then decode to motions that differ between neighbours on a face whose crease
    // sits a control point over, and the skin folds (mouthSmileLeft on the demo face: 2441
    // samples' normals turned past 60 degrees, 449 with k = 8, 422 with k = 12; 415 in fixed
    // face axes, of which some 380 are the lids' own pose).
    constexpr int k = kControlFrameSpans;
    const SplineSurface& g = face.global_shape;
    const int nu = g.nu(), nw = g.nw();
    const int j0 = std::max(0, j - k), j1 = std::min(nw - 1, j + k);
    Vec3d su(0.0), sw(0.0);
    for (int d = -k; d <= k; ++d) {
        const int row = std::clamp(j + d, 0, nw - 1), column = ((i + d) % nu + nu) % nu;  // u is periodic
        su += g.control((i + k) % nu, row) - g.control(((i - k) % nu + nu) % nu, row);
        sw += g.control(column, j1) - g.control(column, j0);
    }
    DerivativeFrame f;
    f.length = face.face_width > 0 ? face.face_width : 1.0;
    f.n = su.cross(sw).normalized();
    f.su = su.normalized() * f.length;
    f.sw = sw.normalized() * f.length;
    return f;
}

}  // namespace kao
