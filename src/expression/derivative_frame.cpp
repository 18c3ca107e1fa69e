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
    // The posed skin's patch over that span (an opening's side copy where it has one).
    const SplineSurface* src = &s;
    for (const OpeningSides& o : face.openings) {
        const OpeningRegion& r = *o.region;
        if (bu[size_t(ku)] >= r.u0 - 1e-9 && bu[size_t(ku + 1)] <= r.u1 + 1e-9) {
            if (bw[size_t(kw)] >= r.top_w - 1e-9 && bw[size_t(kw + 1)] <= r.seam_w + 1e-9) src = &o.upper;
            if (bw[size_t(kw)] >= r.seam_w - 1e-9 && bw[size_t(kw + 1)] <= r.bottom_w + 1e-9) src = &o.lower;
        }
    }
    const BiquarticPatch patch = src->patch(ku, kw);
    const double hu = bu[size_t(ku + 1)] - bu[size_t(ku)], hw = bw[size_t(kw + 1)] - bw[size_t(kw)];
    // The node is the start of the span after it and the end of the one before.
    const PatchSample ps = patch.sample(forward_u ? 0.0 : 1.0, fw ? 0.0 : 1.0);
    DerivativeFrame f;
    f.su = ps.pu / hu;
    f.sw = ps.pw / hw;
    f.n = f.su.cross(f.sw).normalized();
    f.length = face.face_width > 0 ? face.face_width : 1.0;
    return f;
}

DerivativeFrame control_frame(const FaceSurface& face, int i, int j) {
    const SplineSurface& s = face.fine_photographed;
    const double u = s.u().greville(i), w = std::clamp(s.w().greville(j), 1e-6, 1 - 1e-6);
    const int ku = s.u().span_of(u), kw = s.w().span_of(w);
    const auto& bu = s.u().breaks();
    const auto& bw = s.w().breaks();
    const double hu = bu[size_t(ku + 1)] - bu[size_t(ku)], hw = bw[size_t(kw + 1)] - bw[size_t(kw)];
    double lu = (u - bu[size_t(ku)]) / hu;
    lu -= std::floor(lu);  // periodic u
    const PatchSample ps = s.patch(ku, kw).sample(lu, (w - bw[size_t(kw)]) / hw);
    DerivativeFrame f;
    f.su = ps.pu / hu;
    f.sw = ps.pw / hw;
    f.n = f.su.cross(f.sw).normalized();
    f.length = face.face_width > 0 ? face.face_width : 1.0;
    return f;
}

}  // namespace kao
