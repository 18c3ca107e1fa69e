// The face surface build: S3.1 profiles and coarse surface, S3.2 refinement and local solves.
#include "face/face_surface.h"
#include "base/error.h"
#include "face/face_layout.h"
#include "face/grid_openings.h"
#include "face/landmarks.h"
#include "face/opening_corners.h"
#include <tbb/parallel_invoke.h>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <set>

namespace kao {

namespace {

// A function of w through key values, linear between neighbouring keys (so a value depends on
// the two keys around it only), constant (or linearly continued) beyond the ends.
class Profile {
public:
    // From the crown (a key at w = 0) to the next key the head is a dome, not a cone: that first
    // piece follows a quarter ellipse, rising like sin (widths, depths) or like 1 - cos (heights).
    enum class Crown { Linear, Sine, OneMinusCosine };
    explicit Profile(Crown crown = Crown::Linear) : crown_(crown) {}
    void add(double w, double v) { keys_.push_back({w, v}); }
    bool empty() const { return keys_.empty(); }
    void finish() {
        std::sort(keys_.begin(), keys_.end());
        // Keys at one w (a left/right pair) become their mean.
        std::vector<std::pair<double, double>> merged;
        for (size_t i = 0; i < keys_.size();) {
            size_t j = i;
            double sum = 0;
            while (j < keys_.size() && keys_[j].first == keys_[i].first) sum += keys_[j++].second;
            merged.push_back({keys_[i].first, sum / double(j - i)});
            i = j;
        }
        keys_ = merged;
    }
    double at(double w, bool extrapolate = false) const {
        if (keys_.size() == 1) return keys_[0].second;
        size_t k = 0;
        while (k + 2 < keys_.size() && keys_[k + 1].first < w) ++k;
        const auto& [w0, v0] = keys_[k];
        const auto& [w1, v1] = keys_[k + 1];
        if (!extrapolate) {
            if (w <= keys_.front().first) return keys_.front().second;
            if (w >= keys_.back().first) return keys_.back().second;
        }
        double f = (w - w0) / (w1 - w0);
        if (k == 0 && w0 == 0.0 && f >= 0 && f <= 1 && crown_ != Crown::Linear)
            f = crown_ == Crown::Sine ? std::sin(0.5 * kPi * f) : 1 - std::cos(0.5 * kPi * f);
        return v0 + (v1 - v0) * f;
    }

private:
    Crown crown_;
    std::vector<std::pair<double, double>> keys_;
};

// One pass per level: each further pass would carry a point one support further, past the
// locality that S3 promises (the chin never reaching the eyes).
constexpr int kSmoothingPasses = 1;

// S3.1's key curves of one face.
struct HeadProfiles {
    Profile x0, y_front{Profile::Crown::OneMinusCosine}, z_front{Profile::Crown::Sine},
        y_back{Profile::Crown::OneMinusCosine}, z_back{Profile::Crown::Sine}, half_width{Profile::Crown::Sine};
    double z_ears = 0;
    Vec3d vertex;

    Vec3d shape(double u, double w) const {
        const double t = face_angle(u), c = std::cos(t), s = std::sin(t);
        const double zf = z_front.at(w), zb = z_back.at(w);
        const double y = y_front.at(w, true) * 0.5 * (1 + c) + y_back.at(w, true) * 0.5 * (1 - c);
        const double z = c >= 0 ? z_ears + (zf - z_ears) * c : z_ears + (z_ears - zb) * c;
        return Vec3d(x0.at(w) + half_width.at(w) * s, y, z);
    }
};

const FeaturePoint* find_point(const FaceBuildInput& in, const std::string& name) {
    for (const FeaturePoint& p : in.points)
        if (p.name == name) return &p;
    return nullptr;
}

HeadProfiles make_profiles(const FaceBuildInput& in) {
    const FaceLayout& layout = face_layout();
    HeadProfiles h;
    const FeaturePoint* v = find_point(in, "v");
    if (!v || v->known != kKnownAll) throw InputError("", "v", "the vertex (top of the head) is needed on both photos");
    h.vertex = v->position;
    int ears = 0;
    for (const FeaturePoint& p : in.points) {
        const auto l = find_landmark(p.name);
        const Vec2d uw = layout.node.at(p.name);
        const bool back = std::cos(face_angle(uw.x)) < 0;
        if (l->side == Side::Medial) {
            if (p.known & kKnownX) h.x0.add(uw.y, p.position.x);
            if (p.known & kKnownY) (back ? h.y_back : h.y_front).add(uw.y, p.position.y);
            if (p.known & kKnownZ) (back ? h.z_back : h.z_front).add(uw.y, p.position.z);
        }
        if (p.name == "v") {
            h.y_back.add(0.0, p.position.y);
            h.z_back.add(0.0, p.position.z);
            h.half_width.add(0.0, 0.0);
        }
        if (l->side != Side::Medial && (p.name.rfind("t_", 0) == 0) && (p.known & kKnownZ)) {
            h.z_ears += p.position.z;
            ++ears;
        }
    }
    h.x0.finish();
    for (const FeaturePoint& p : in.points) {
        const auto l = find_landmark(p.name);
        const double t = face_angle(layout.node.at(p.name).x);
        if (l->side == Side::Medial || !(p.known & kKnownX) || std::abs(std::sin(t)) < 0.7) continue;
        const double w = layout.node.at(p.name).y;
        h.half_width.add(w, std::abs(p.position.x - h.x0.at(w)) / std::abs(std::sin(t)));
    }
    for (Profile* pr : {&h.y_front, &h.z_front, &h.y_back, &h.z_back, &h.half_width}) {
        if (pr->empty()) throw InputError("", "", "too few feature points to lay out the head's profiles");
        pr->finish();
    }
    h.z_ears = ears > 0 ? h.z_ears / ears : 0.5 * (h.z_front.at(0.4) + h.z_back.at(0.4));
    return h;
}

SplineSurface coarse_surface(const HeadProfiles& h, const FaceBuildInput& in) {
    const FaceLayout& layout = face_layout();
    SplineSurface s(QuarticSpline(layout.coarse_u, true), QuarticSpline(layout.coarse_w, false));
    for (int j = 0; j < s.nw(); ++j)
        for (int i = 0; i < s.nu(); ++i) {
            Vec3d p = j == 0 ? h.vertex : h.shape(s.u().greville(i), s.w().greville(j));
            const auto off = in.params.global_offsets.find({i, j});
            if (off != in.params.global_offsets.end() && j > 0) p += Vec3d(off->second.x, 0, off->second.y);
            s.control(i, j) = p;
        }
    return s;
}

// The control points acting at a node, with their weights (exact zeros dropped).
struct NodeSupport {
    std::vector<std::pair<int, int>> cp;
    std::vector<double> weight;
};

NodeSupport node_support(const SplineSurface& s, const Vec2d& uw) {
    const SplineSurface::Support sup = s.support(uw.x, uw.y);
    NodeSupport n;
    for (int b = 0; b < 5; ++b)
        for (int a = 0; a < 5; ++a) {
            const double wgt = sup.wu[a] * sup.ww[b];
            if (std::abs(wgt) < 1e-14 || sup.j[b] == 0) continue;  // row 0 is the pole: never moved
            n.cp.push_back({sup.i[a], sup.j[b]});
            n.weight.push_back(wgt);
        }
    return n;
}

// One level of multilevel B-spline approximation: every feature point asks each control point of
// its support for the share of its residual that the least change would give it; each control
// point moves by the weighted mean of what it is asked. Local (a point reaches its support's
// support) and smooth; it leaves small residuals for the exact solve.
void approximate_points(SplineSurface& s, const std::vector<OutlinePoint>& targets) {
    std::map<std::pair<int, int>, std::pair<Vec3d, Vec3d>> pull;  // control -> (sum w^2 phi, sum w^2) per axis
    for (const OutlinePoint& p : targets) {
        const Vec2d uw = p.uw;
        const NodeSupport sup = node_support(s, uw);
        double norm2 = 0;
        for (double w : sup.weight) norm2 += w * w;
        if (norm2 <= 0) continue;
        const Vec3d r = p.position - s.evaluate(uw.x, uw.y);
        const Vec3d mask(p.known & kKnownX ? 1 : 0, p.known & kKnownY ? 1 : 0, p.known & kKnownZ ? 1 : 0);
        for (size_t k = 0; k < sup.cp.size(); ++k) {
            const double w = sup.weight[k], w2 = w * w;
            auto it = pull.find(sup.cp[k]);
            if (it == pull.end()) it = pull.emplace(sup.cp[k], std::make_pair(Vec3d(0.0), Vec3d(0.0))).first;
            auto& acc = it->second;
            acc.first += r * mask * (w2 * w / norm2);
            acc.second += mask * w2;
        }
    }
    for (const auto& [cp, acc] : pull) {
        Vec3d& c = s.control(cp.first, cp.second);
        if (acc.second.x > 0) c.x += acc.first.x / acc.second.x;
        if (acc.second.y > 0) c.y += acc.first.y / acc.second.y;
        if (acc.second.z > 0) c.z += acc.first.z / acc.second.z;
    }
}

// The least change of the support's control points (those `movable` allows) that puts the
// surface through `target` at `uw` on each known axis.
template <class Movable>
void solve_point(SplineSurface& s, const Vec2d& uw, const Vec3d& target, unsigned known, const Movable& movable) {
    const NodeSupport sup = node_support(s, uw);
    double norm2 = 0;
    for (size_t k = 0; k < sup.cp.size(); ++k)
        if (movable(sup.cp[k])) norm2 += sup.weight[k] * sup.weight[k];
    if (norm2 <= 0) return;
    const Vec3d r = target - s.evaluate(uw.x, uw.y);
    for (size_t k = 0; k < sup.cp.size(); ++k) {
        if (!movable(sup.cp[k])) continue;
        Vec3d& c = s.control(sup.cp[k].first, sup.cp[k].second);
        const double f = sup.weight[k] / norm2;
        if (known & kKnownX) c.x += f * r.x;
        if (known & kKnownY) c.y += f * r.y;
        if (known & kKnownZ) c.z += f * r.z;
    }
}

using ControlSet = std::set<std::pair<int, int>>;

// S3.2 on the shared spline: every point but those on an opening's seam (solved on that side's
// copy, below). Fixing points [S2.5] go first and their control points are then frozen for
// every other point; the frozen set is returned for the seams' solves.
ControlSet solve_points(SplineSurface& s, const FaceBuildInput& in) {
    const FaceLayout& layout = face_layout();
    ControlSet frozen;
    SeamLandmark seam;
    for (int pass = 0; pass < 2; ++pass) {
        for (const FeaturePoint& p : in.points) {
            const bool fixing = find_landmark(p.name)->has(kFixing);
            if (p.name == "v" || fixing != (pass == 0) || seam_landmark(p.name, seam)) continue;
            const NodeSupport sup = node_support(s, layout.node.at(p.name));
            solve_point(s, layout.node.at(p.name), p.position, p.known,
                        [&](const std::pair<int, int>& cp) { return pass == 0 || !frozen.count(cp); });
            if (pass == 0) frozen.insert(sup.cp.begin(), sup.cp.end());
        }
    }
    return frozen;
}

// S3.3: the face file's local corrections, added to the solved control points.
void apply_corrections(SplineSurface& s, const FaceBuildInput& in) {
    for (const auto& [ij, d] : in.params.local_corrections) {
        if (ij.first < 0 || ij.second <= 0 || ij.first >= s.nu() || ij.second >= s.nw())
            throw InputError("", "local_corrections", "control point [" + std::to_string(ij.first) + ", " +
                                 std::to_string(ij.second) + "] is outside the fine grid (" + std::to_string(s.nu()) +
                                 " x " + std::to_string(s.nw()) + ", row 0 is the crown's pole)");
        s.control(ij.first, ij.second) += d;
    }
}

// Whether `s`'s last row is one point: the neck's closed end (face/neck_end).
bool neck_closed(const SplineSurface& s) {
    const int end = s.nw() - 1;
    for (int i = 1; i < s.nu(); ++i)
        if (s.control(i, end) != s.control(0, end)) return false;
    return true;
}

// The last row made one point again, its mean: the smoothing levels and the solve move each
// column by its own few units in the last place there, which would leave a pinhole.
void close_neck(SplineSurface& s) {
    const int nu = s.nu(), end = s.nw() - 1;
    Vec3d mean(0.0);
    for (int i = 0; i < nu; ++i) mean += s.control(i, end) / double(nu);
    for (int i = 0; i < nu; ++i) s.control(i, end) = mean;
}

// An expression blend's dense motion [S2.4], added to a built spline's control points (the
// shared spline's or an opening side's: they share the fine grid).
void add_skin_motion(SplineSurface& s, const FaceBuildInput& in) {
    if (in.skin_motion.empty()) return;
    if (in.skin_motion.size() != size_t(s.nu()) * size_t(s.nw()))
        throw RenderError("skin motion for " + std::to_string(in.skin_motion.size()) + " control points on a grid of " +
                          std::to_string(s.nu()) + " x " + std::to_string(s.nw()));
    const int nu = s.nu(), end = s.nw() - 1;
    for (int j = 1; j < end; ++j)  // row 0 is the crown's pole
        for (int i = 0; i < nu; ++i) s.control(i, j) += in.skin_motion[size_t(i) + size_t(nu) * size_t(j)];
    // A closed neck's end (face/neck_end), one point, moves as one, by its columns' mean motion:
    // each column's frame turns with the column, and decoded alone the point would split.
    const bool closed = neck_closed(s);
    for (int i = 0; i < nu; ++i) s.control(i, end) += in.skin_motion[size_t(i) + size_t(nu) * size_t(end)];
    if (closed) close_neck(s);
}

// The openings' two sides: copies of the shared spline; the seam's own points solved on the
// side(s) they belong to, moving only that opening's control points.
std::vector<OpeningSides> open_seams(const SplineSurface& fine, const FaceBuildInput& in, const ControlSet& frozen,
                                     const std::vector<OpeningRegion>& regions) {
    const FaceLayout& layout = face_layout();
    std::vector<OpeningSides> out;
    for (const OpeningRegion& r : regions) {
        OpeningSides o{&r, fine, fine, {}};
        const std::set<int> is(r.seam_i.begin(), r.seam_i.end()), js(r.j.begin(), r.j.end());
        auto movable = [&](const std::pair<int, int>& cp) {
            return is.count(cp.first) && js.count(cp.second) && !frozen.count(cp);
        };
        SeamLandmark seam;
        for (const FeaturePoint& p : in.points) {
            if (!seam_landmark(p.name, seam) || seam.opening != r.kind) continue;
            if (seam.side != SeamSide::Lower) solve_point(o.upper, layout.node.at(p.name), p.position, p.known, movable);
            if (seam.side != SeamSide::Upper) solve_point(o.lower, layout.node.at(p.name), p.position, p.known, movable);
        }
        out.push_back(std::move(o));
    }
    return out;
}

// The layout's splines and refinement maps, from the coarse grid through the levels to the fine
// grid: they depend on the knots only, so every build shares one copy.
struct LevelChain {
    std::vector<QuarticSpline> u, w;                         // coarse, levels..., fine
    std::vector<std::vector<QuarticSpline::Row>> ru, rw;     // from entry k to entry k + 1
};

const LevelChain& level_chain() {
    static const LevelChain chain = [] {
        const FaceLayout& l = face_layout();
        LevelChain c;
        c.u.emplace_back(l.coarse_u, true);
        c.w.emplace_back(l.coarse_w, false);
        for (size_t k = 0; k < l.level_u.size(); ++k) {
            c.u.emplace_back(l.level_u[k], true);
            c.w.emplace_back(l.level_w[k], false);
        }
        c.u.emplace_back(l.fine_u, true);
        c.w.emplace_back(l.fine_w, false);
        for (size_t k = 0; k + 1 < c.u.size(); ++k) {
            c.ru.push_back(c.u[k].refinement(c.u[k + 1]));
            c.rw.push_back(c.w[k].refinement(c.w[k + 1]));
        }
        return c;
    }();
    return chain;
}

}  // namespace

const FeatureFit* FaceSurface::fit(const std::string& name) const {
    for (const FeatureFit& f : fits)
        if (f.name == name) return &f;
    return nullptr;
}

Vec3d FaceSurface::evaluate(double u, double w, bool lower) const { return evaluate_skin(fine, openings, u, w, lower); }

Vec3d FaceSurface::evaluate_photographed(double u, double w, bool lower) const {
    return evaluate_skin(fine_photographed, photographed, u, w, lower);
}

Vec3d FaceSurface::landmark_point(const std::string& name, bool as_photographed) const {
    const Vec2d uw = face_layout().node.at(name);
    SeamLandmark seam;
    const bool lower = seam_landmark(name, seam) && seam.side == SeamSide::Lower;
    return as_photographed ? evaluate_photographed(uw.x, uw.y, lower) : evaluate(uw.x, uw.y, lower);
}

std::vector<BiquarticPatch> FaceSurface::skin_patches(bool as_photographed) const {
    return as_photographed ? assemble_skin(fine_photographed, photographed) : assemble_skin(fine, openings);
}

size_t FaceSurface::patch_count() const {
    const auto spans = [](const SplineSurface& s) { return size_t(s.u().spans()) * size_t(s.w().spans()); };
    size_t n = skin_patch_count() + spans(mouth.cavity);
    for (const auto& t : mouth.teeth)
        if (t) n += spans(*t);
    return n;
}

FacePatches FaceSurface::patches(bool with_reference) const {
    FacePatches out;
    if (with_reference)  // the posed skin and the skin as photographed side by side
        tbb::parallel_invoke([&] { out.patches = skin_patches(false); }, [&] { out.reference = skin_patches(true); });
    else
        out.patches = skin_patches(false);
    out.part.assign(out.patches.size(), FacePart::Skin);
    auto add = [&](const SplineSurface& s, FacePart part) {
        for (const BiquarticPatch& p : s.patches()) {
            out.patches.push_back(p);
            if (with_reference) out.reference.push_back(p);
            out.part.push_back(part);
        }
    };
    add(mouth.cavity, FacePart::Cavity);
    for (const auto& t : mouth.teeth)
        if (t) add(*t, FacePart::Teeth);
    return out;
}

namespace {

// The smoothing levels' targets: every feature point but the pole's, and the outline's points.
std::vector<OutlinePoint> point_targets(const FaceBuildInput& in, std::vector<OutlinePoint> targets) {
    const FaceLayout& layout = face_layout();
    for (const FeaturePoint& p : in.points)
        if (p.name != "v") targets.push_back({layout.node.at(p.name), p.position, p.known});
    return targets;
}

// Refines `s` from the coarse grid through the smoothing levels (approximating `targets` on each)
// to the fine grid.
SplineSurface smoothed_to_fine(SplineSurface s, const std::vector<OutlinePoint>& targets) {
    const LevelChain& chain = level_chain();
    for (size_t k = 0; k + 1 < chain.u.size(); ++k) {
        s = s.refined(chain.u[k + 1], chain.w[k + 1], chain.ru[k], chain.rw[k]);
        if (k + 2 < chain.u.size())  // the smoothing levels
            for (int pass = 0; pass < kSmoothingPasses; ++pass) approximate_points(s, targets);
    }
    return s;
}

// The global shape from the fitted head [S4.3 extended; docs/ARCHITECTURE.md]: its net, plus a displacement carried
// smoothly through the smoothing levels from each feature point's residual on that net, so the
// exact solve that follows is left with small local corrections.
SplineSurface head_shape(const SplineSurface& head_net, const FaceBuildInput& in) {
    // No outline snapping here: the head's fit has followed the photos' silhouettes already, and
    // S4.2's rows at fixed u (tried on the head net) pulled the front outline away from them.
    std::vector<OutlinePoint> residuals;
    for (const OutlinePoint& t : point_targets(in, {}))
        residuals.push_back({t.uw, t.position - head_net.evaluate(t.uw.x, t.uw.y), t.known});
    const FaceLayout& layout = face_layout();
    const SplineSurface zero(QuarticSpline(layout.coarse_u, true), QuarticSpline(layout.coarse_w, false));
    SplineSurface s = smoothed_to_fine(zero, residuals);
    for (int j = 0; j < s.nw(); ++j)
        for (int i = 0; i < s.nu(); ++i) s.control(i, j) += head_net.control(i, j);
    return s;
}

// The global shape (the fitted head's net, or S3.1's profiles and coarse surface) through the
// smoothing levels to the fine grid.
SplineSurface global_shape(const FaceBuildInput& in) {
    if (in.head) return head_shape(in.head->net, in);
    // S3.1's analytic profiles, where no head model is given
    const HeadProfiles profiles = make_profiles(in);
    const SplineSurface coarse = coarse_surface(profiles, in);
    std::vector<OutlinePoint> outline;
    if (in.front_silhouette && in.side_silhouette)
        outline = outline_points(coarse, in.mapping, in.shows, *in.front_silhouette, *in.side_silhouette);
    return smoothed_to_fine(coarse, point_targets(in, outline));
}

// `in` with every feature point less the skin motion at its node: what the surface is built from
// before the motion is added, so that it is not counted twice (a point riding on the motion then
// gives the neutral face's surface, and the skin moves by exactly the motion).
FaceBuildInput less_skin_motion(const FaceBuildInput& in) {
    FaceBuildInput out = in;
    const FaceLayout& layout = face_layout();
    const SplineSurface motion = skin_motion_spline(in.skin_motion);
    for (FeaturePoint& p : out.points) {
        const Vec2d uw = layout.node.at(p.name);
        p.position -= motion.evaluate(uw.x, uw.y);
    }
    out.skin_motion.clear();
    return out;
}

// S3.1 and S3.2 on the shared spline: the global shape (kept in `global`), the exact solve and
// the local corrections.
SplineSurface build_shared_spline(const FaceBuildInput& in, ControlSet& frozen, SplineSurface& global) {
    SplineSurface level = global_shape(in);
    global = level;
    frozen = solve_points(level, in);
    apply_corrections(level, in);
    if (in.head && neck_closed(in.head->net)) close_neck(level);
    return level;
}

// A margin tucks in as its opening opens, fully from this angle on: closed lids and lips meet.
constexpr double kFullTuckDeg = 15.0;

// The lids about their eyeball's centre, the lower lip about the jaw axis: the face file's
// angles plus the pose's.
void pose_openings(FaceSurface& f, const FaceParameters& params, const FacePose& fp) {
    auto tuck_share = [](double open_deg) { return std::clamp(open_deg / kFullTuckDeg, 0.0, 1.0); };
    for (OpeningSides& o : f.openings) {
        OpeningPose pose;
        if (o.region->kind == OpeningKind::Mouth) {
            // The lips' part turns the lower lip alone; the lower lip also takes the share of the
            // jaw's turn that the jaw weight leaves it (so its middle follows the jaw in full).
            pose.center = f.jaw.point;
            pose.axis = f.jaw.direction;
            pose.lower_angle = radians(params.mouth.lips_part_deg);
            const double jaw = radians(fp.jaw_deg);
            const double u_mid = 0.5 * (o.region->seam_u0 + o.region->seam_u1);
            pose.lower_rigid = [jaw, u_mid](double w) { return jaw * (1 - jaw_weight(u_mid, w)); };
            pose.tuck = params.mouth.tuck * tuck_share(params.mouth.lips_part_deg + fp.jaw_deg);
        } else {
            const int k = o.region->kind == OpeningKind::EyeLeft ? 0 : 1;
            const Eyeball& e = f.eyes[k];
            const double up = params.lids.upper_deg + fp.upper_lid_deg[k], down = params.lids.lower_deg + fp.lower_lid_deg[k];
            pose.center = e.center;
            pose.upper_angle = radians(up);
            pose.lower_angle = radians(down);
            pose.tuck = params.lids.tuck * tuck_share(up + down);
            // Lid skin a little thicker than the clearance, so the sag between control points
            // stays clear.
            pose.rest_radius = e.radius * (1 + 4 * params.eyes.clearance_per_radius);
            pose.rest_above = o.region->seam_w - o.region->top_w;
            pose.rest_below = o.region->bottom_w - o.region->seam_w;
        }
        pose_opening(o, pose);
    }
}

// The gaze [S5.1]: each eyeball's axis turned by the pose's yaw (about +Y) and pitch.
void turn_eyes(FaceSurface& f, const FacePose& fp) {
    for (int k = 0; k < 2; ++k) {
        const double yaw = radians(fp.eye_yaw_deg[k]), pitch = radians(fp.eye_pitch_deg[k]);
        f.eyes[k].forward = Vec3d(std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch));
    }
}

}  // namespace

SplineSurface skin_motion_spline(const std::vector<Vec3d>& motion) {
    SplineSurface m = fine_grid();
    if (motion.size() != size_t(m.nu()) * size_t(m.nw()))
        throw RenderError("skin motion for " + std::to_string(motion.size()) + " control points on a grid of " +
                          std::to_string(m.nu()) + " x " + std::to_string(m.nw()));
    for (int j = 0; j < m.nw(); ++j)
        for (int i = 0; i < m.nu(); ++i) m.control(i, j) = motion[size_t(i) + size_t(m.nu()) * size_t(j)];
    return m;
}

FaceSurface build_face_surface(const FaceBuildInput& in) {
    ControlSet frozen;
    FaceSurface f;
    {
        // An expression's dense motion goes on last, on the shared spline and both sides of every
        // opening alike: the solve, the seams and the corners' G1 joins (which straighten each
        // corner's line, not linearly in the motion) run on the points less the motion, so the
        // skin moves by exactly the motion wherever the points ride on it.
        const bool moved = !in.skin_motion.empty();
        const FaceBuildInput base = moved ? less_skin_motion(in) : FaceBuildInput();
        const FaceBuildInput& b = moved ? base : in;
        f.fine_photographed = build_shared_spline(b, frozen, f.global_shape);
        f.photographed = open_seams(f.fine_photographed, b, frozen, grid_opening_regions(f.fine_photographed));
        join_corners_g1(f.photographed, f.fine_photographed);  // S3.4: the corners' G1 joins
        if (moved) {
            add_skin_motion(f.fine_photographed, in);
            for (OpeningSides& o : f.photographed) {
                add_skin_motion(o.upper, in);
                add_skin_motion(o.lower, in);
            }
        }
    }
    for (const FeaturePoint& p : in.points) {
        FeatureFit fit{p.name, p.position, f.landmark_point(p.name, true), p.known, 0};
        const Vec3d d = fit.on_surface - fit.target;
        fit.residual = std::sqrt((p.known & kKnownX ? d.x * d.x : 0) + (p.known & kKnownY ? d.y * d.y : 0) +
                                 (p.known & kKnownZ ? d.z * d.z : 0));
        f.fits.push_back(fit);
    }
    const FeatureFit *zl = f.fit("zy_l"), *zr = f.fit("zy_r");
    if (zl && zr) f.face_width = (zl->on_surface - zr->on_surface).length();
    const SkinFunction photographed = [&](double u, double w) { return f.evaluate_photographed(u, w); };
    for (int k = 0; k < 2; ++k) {
        const std::string side = k == 0 ? "l" : "r";
        const OpeningRegion& eye = *f.photographed[size_t(k)].region;
        auto on_lid = [&](double u, double w) {
            return u > eye.u0 && u < eye.u1 && w > eye.top_w && w < eye.bottom_w;
        };
        const EyeSphere start = in.head && in.head->interior
                                    ? in.head->interior->eyes[k]
                                    : eyeball_from_corners(f.fit("en_" + side)->on_surface,
                                                           f.fit("ex_" + side)->on_surface, in.params.eyes);
        f.eyes[k] = place_eyeball(photographed, side, start, in.params.eyes, on_lid);
    }
    f.jaw = jaw_axis(f.fit("t_l")->on_surface, f.fit("t_r")->on_surface, f.face_width);
    // The pose [S5.1]: the jaw turns the lower face, then the openings' own poses.
    f.fine = f.fine_photographed;
    f.openings = f.photographed;
    const double jaw = radians(in.pose.jaw_deg);
    turn_jaw(f.fine, f.jaw, jaw);
    for (OpeningSides& o : f.openings) {
        turn_jaw(o.upper, f.jaw, jaw);
        turn_jaw(o.lower, f.jaw, jaw);
    }
    pose_openings(f, in.params, in.pose);
    join_corners_g1(f.openings, f.fine);  // again on the posed sides
    turn_eyes(f, in.pose);
    const SkinFunction posed = [&](double u, double w) { return f.evaluate(u, w); };
    for (const Eyeball& e : f.eyes)
        f.eye_interference_samples += eye_interference(posed, e, in.params.eyes.clearance_per_radius * e.radius);
    const DentalArch arch = in.head && in.head->interior
                                ? in.head->interior->dental_arch
                                : arch_from_corners(f.fit("ch_l")->on_surface, f.fit("ch_r")->on_surface,
                                                    f.fit("sto")->on_surface, in.params.teeth);
    f.mouth = build_mouth_interior(arch, f.jaw, radians(in.params.mouth.lips_part_deg + in.pose.jaw_deg),
                                   in.params.teeth, posed);
    return f;
}

}  // namespace kao
