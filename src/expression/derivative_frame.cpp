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
    const SplineSurface& s = face.fine_photographed;
    const double u = s.u().greville(i), w = std::clamp(s.w().greville(j), 1e-6, 1 - 1e-6);
    const int ku = s.u().span_of(u), kw = s.w().span_of(w);
    const auto& bu = s.u().breaks();
    const auto& bw = s.w().breaks();
    double lu = (u - bu[size_t(ku)]) / (bu[size_t(ku + 1)] - bu[size_t(ku)]);
    lu -= std::floor(lu);  // periodic u
    DerivativeFrame f = frame_on_span(s, ku, kw, lu, (w - bw[size_t(kw)]) / (bw[size_t(kw + 1)] - bw[size_t(kw)]), face.face_width);
    // The derivatives' directions at the face's scale: their lengths vary sharply from control
    // point to control point where the parameterisation is stretched (the mouth corners' G1
    // joins, where outline pulls bend the jaw), and dense motion decoded on them peaked there.
    f.su = f.su.normalized() * f.length;
    f.sw = f.sw.normalized() * f.length;
    return f;
}

}  // namespace kao
