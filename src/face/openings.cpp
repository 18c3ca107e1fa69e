// Openings: the regions from the face layout, the sides' copies posed, the skin assembled.
#include "face/openings.h"
#include "face/face_layout.h"
#include "face/opening_corners.h"
#include <algorithm>
#include <cmath>
#include <set>

namespace kao {

namespace {

constexpr double kEps = 1e-9;

// Control points of `s` whose every span lies inside [lo, hi].
std::vector<int> inside_controls(const QuarticSpline& s, double lo, double hi) {
    const std::vector<double>& b = s.breaks();
    std::vector<int> state(size_t(s.control_count()), 0);  // 0 unseen, 1 inside, 2 reaches outside
    for (int k = 0; k < s.spans(); ++k) {
        const bool in = b[size_t(k)] >= lo - kEps && b[size_t(k + 1)] <= hi + kEps;
        for (int a = 0; a < 5; ++a) {
            int& st = state[size_t(s.active(k, a))];
            st = in ? std::max(st, 1) : 2;
        }
    }
    std::vector<int> out;
    for (int i = 0; i < s.control_count(); ++i)
        if (state[size_t(i)] == 1) out.push_back(i);
    return out;
}

// The opening between corner landmarks a and b, its region widened by `pad` (a fraction of the
// seam's length) either side, out to the next knots.
OpeningRegion make_region(const SplineSurface& fine, OpeningKind kind, const std::string& name, const std::string& a,
                          const std::string& b, const std::string& top, const std::string& bottom, double pad,
                          double pad_below) {
    const FaceLayout& l = face_layout();
    OpeningRegion r;
    r.kind = kind;
    r.name = name;
    r.seam_u0 = std::min(l.node.at(a).x, l.node.at(b).x);
    r.seam_u1 = std::max(l.node.at(a).x, l.node.at(b).x);
    const std::vector<double>& bu = fine.u().breaks();
    const double lo = r.seam_u0 - pad * (r.seam_u1 - r.seam_u0), hi = r.seam_u1 + pad * (r.seam_u1 - r.seam_u0);
    r.u0 = *(std::upper_bound(bu.begin(), bu.end(), lo + kEps) - 1);
    r.u1 = *std::lower_bound(bu.begin(), bu.end(), hi - kEps);
    r.seam_w = l.node.at(a).y;
    r.top_w = l.node.at(top).y;
    const std::vector<double>& bw = fine.w().breaks();
    r.bottom_w = *std::lower_bound(bw.begin(), bw.end(), l.node.at(bottom).y + pad_below - kEps);
    r.i = inside_controls(fine.u(), r.u0, r.u1);
    r.seam_i = inside_controls(fine.u(), r.seam_u0, r.seam_u1);
    r.j = inside_controls(fine.w(), r.top_w, r.bottom_w);
    return r;
}

bool span_inside(const std::vector<double>& b, int k, double lo, double hi) {
    return b[size_t(k)] >= lo - kEps && b[size_t(k + 1)] <= hi + kEps;
}

}  // namespace

std::vector<OpeningRegion> opening_regions(const SplineSurface& fine) {
    // An eye's region is its orbit: from the brow to a little below the orbit's rim, a third of
    // the eye's width beyond each corner, where the skin rests on the eyeball too.
    return {make_region(fine, OpeningKind::EyeLeft, "eye_l", "en_l", "ex_l", "sci_l", "or_l", 1.0 / 3, 0.03),
            make_region(fine, OpeningKind::EyeRight, "eye_r", "en_r", "ex_r", "sci_r", "or_r", 1.0 / 3, 0.03),
            make_region(fine, OpeningKind::Mouth, "mouth", "ch_r", "ch_l", "sn", "sl", 0.0, 0.0)};
}

bool seam_landmark(const std::string& name, SeamLandmark& out) {
    if (name == "ps_l" || name == "ps_r" || name == "pi_l" || name == "pi_r") {
        out.opening = name.back() == 'l' ? OpeningKind::EyeLeft : OpeningKind::EyeRight;
        out.side = name[1] == 's' ? SeamSide::Upper : SeamSide::Lower;
        return true;
    }
    if (name == "sto") {
        out = {OpeningKind::Mouth, SeamSide::Both};
        return true;
    }
    return false;
}

void pose_opening(OpeningSides& sides, const OpeningPose& pose) {
    const OpeningRegion& r = *sides.region;
    const Vec3d axis = pose.axis.normalized();
    // Lids rest on the eyeball (radial, so it commutes with the turns about its centre): done
    // last, it also stops a tucked margin at the eyeball's surface.
    // The upper lid rests a little further out (inside the seam's range, where the two sides may
    // differ), so that closed past the lower lid it covers it.
    auto rest = [&](Vec3d& p, double g, double radius) {
        if (radius <= 0 || g <= r.seam_w - pose.rest_above || g >= r.seam_w + pose.rest_below) return;
        const Vec3d d = p - pose.center;
        if (d.length() < radius) p = pose.center + d.normalized() * radius;
    };
    const std::set<int> seam(r.seam_i.begin(), r.seam_i.end());
    for (int j : r.j) {
        const double g = sides.upper.w().greville(j);
        const double fade_up = r.upper_share(g), fade_down = r.lower_share(g);
        for (int i : r.i) {
            Vec3d& up = sides.upper.control(i, j);
            Vec3d& lo = sides.lower.control(i, j);
            if (seam.count(i)) {  // only these may part the two sides
                const double taper = r.seam_taper(sides.upper.u().greville(i));
                up = pose.center + rotate_about(up - pose.center, axis, -pose.upper_angle * fade_up * taper);
                if (g > r.seam_w) up += (pose.center - up) * (pose.tuck * taper);
                const double rigid = pose.lower_rigid ? pose.lower_rigid(g) : 0.0;
                lo = pose.center + rotate_about(lo - pose.center, axis, (pose.lower_angle * fade_down + rigid) * taper);
                if (g < r.seam_w) lo += (pose.center - lo) * (pose.tuck * taper);
            }
            rest(up, g, pose.rest_radius * (seam.count(i) ? 1.03 : 1.0));
            rest(lo, g, pose.rest_radius);
        }
    }
}

namespace {

// Which copy owns span (ku, kw): -1 the shared spline, else 2 * opening + (0 upper, 1 lower).
int span_owner(const std::vector<OpeningSides>& openings, const SplineSurface& fine, int ku, int kw) {
    const std::vector<double>& bu = fine.u().breaks();
    const std::vector<double>& bw = fine.w().breaks();
    for (size_t k = 0; k < openings.size(); ++k) {
        const OpeningRegion& r = *openings[k].region;
        if (!span_inside(bu, ku, r.u0, r.u1)) continue;
        if (span_inside(bw, kw, r.top_w, r.seam_w)) return int(2 * k);
        if (span_inside(bw, kw, r.seam_w, r.bottom_w)) return int(2 * k + 1);
    }
    return -1;
}

// The spline of an owner index (span_owner).
const SplineSurface& owner_surface(const std::vector<OpeningSides>& openings, const SplineSurface& fine, int o) {
    return o < 0 ? fine : o % 2 == 0 ? openings[size_t(o / 2)].upper : openings[size_t(o / 2)].lower;
}

}  // namespace

const SplineSurface& span_surface(const std::vector<OpeningSides>& openings, const SplineSurface& fine, int ku, int kw) {
    return owner_surface(openings, fine, span_owner(openings, fine, ku, kw));
}

bool is_seam_border(const std::vector<OpeningSides>& openings, const SplineSurface& fine, int ku, int kw) {
    const std::vector<double>& bw = fine.w().breaks();
    if (kw <= 0) return false;
    for (size_t k = 0; k < openings.size(); ++k) {
        const OpeningRegion& r = *openings[k].region;
        if (std::abs(bw[size_t(kw)] - r.seam_w) < kEps && span_inside(fine.u().breaks(), ku, r.seam_u0, r.seam_u1) &&
            span_owner(openings, fine, ku, kw) == int(2 * k + 1))
            return true;
    }
    return false;
}

std::vector<BiquarticPatch> assemble_skin(const SplineSurface& fine, const std::vector<OpeningSides>& openings) {
    const int su = fine.u().spans(), sw = fine.w().spans();
    // Each span's source and each border's seam flag, once (the grid is large).
    std::vector<int> owner(size_t(su) * size_t(sw));
    std::vector<char> seam(owner.size(), 0);
    for (int kw = 0; kw < sw; ++kw)
        for (int ku = 0; ku < su; ++ku) {
            owner[size_t(ku + su * kw)] = span_owner(openings, fine, ku, kw);
            seam[size_t(ku + su * kw)] = owner[size_t(ku + su * kw)] >= 0 && is_seam_border(openings, fine, ku, kw);
        }
    std::vector<BiquarticPatch> out(owner.size());
    for (size_t k = 0; k < out.size(); ++k) out[k] = owner_surface(openings, fine, owner[k]).patch(int(k) % su, int(k) / su);
    share_grid_borders(out, su, sw, fine.u().periodic(), [&](int ku, int kw) { return seam[size_t(ku + su * kw)] != 0; });
    apply_corner_turns(openings, out, su);  // interior control points only: the shared borders stay shared
    return out;
}

Vec3d evaluate_skin(const SplineSurface& fine, const std::vector<OpeningSides>& openings, double u, double w,
                    bool lower) {
    for (const OpeningSides& o : openings) {
        const OpeningRegion& r = *o.region;
        if (u < r.u0 || u > r.u1) continue;
        const bool below = w == r.seam_w ? lower : w > r.seam_w;
        if (w < r.top_w || w > r.bottom_w) continue;
        return (below ? o.lower : o.upper).evaluate(u, w) + corner_turn_offset(o, fine, below, u, w);
    }
    return fine.evaluate(u, w);
}

}  // namespace kao
