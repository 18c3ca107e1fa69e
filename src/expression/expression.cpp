// Expression: encoding against the derivative frames, decoding and blending, the jaw's turn.
#include "expression/expression.h"
#include "expression/derivative_frame.h"
#include "base/error.h"
#include "face/face_layout.h"
#include "face/landmarks.h"
#include <cmath>
#include <optional>

namespace kao {

namespace {

// A point turned about the jaw axis by its node's share of the jaw's angle [S5.1].
Vec3d turned_by_jaw(const FaceSurface& f, const std::string& landmark, const Vec3d& p, double jaw) {
    const Vec2d uw = face_layout().node.at(landmark);
    return f.jaw.turn(p, jaw * jaw_weight(uw.x, uw.y));
}

// The neutral position of a landmark: on the skin as photographed, where the S3 solve puts it
// (the face file's lid and lip poses come after the solve, and so do an expression's angles).
Vec3d neutral_point(const FaceSurface& f, const std::string& name) { return f.landmark_point(name, true); }

// The weighted sum of a landmark's decoded displacements; false when no expression moves it.
bool displacement(const FaceSurface& neutral, const std::string& name, const std::vector<WeightedExpression>& blend,
                  Vec3d& out) {
    bool any = false;
    out = Vec3d(0.0);
    for (const WeightedExpression& we : blend) {
        const auto it = we.expression->points.find(name);
        if (it == we.expression->points.end() || we.weight == 0) continue;
        const EncodedDisplacement& d = it->second;
        out += derivative_frame(neutral, name, d.forward_u, d.forward_w).decode(d.abc) * we.weight;
        any = true;
    }
    return any;
}

// An expression's control point must be on the face's fine grid, below the crown's pole row.
void check_control(const SplineSurface& s, const std::pair<int, int>& ij) {
    if (ij.first < 0 || ij.second <= 0 || ij.first >= s.nu() || ij.second >= s.nw())
        throw InputError("", "controls", "control point [" + std::to_string(ij.first) + ", " + std::to_string(ij.second) +
                                             "] is outside the fine grid (" + std::to_string(s.nu()) + " x " +
                                             std::to_string(s.nw()) + ", row 0 is the crown's pole)");
}

}  // namespace

Expression encode_expression(const std::string& name, const FaceSurface& neutral, const std::map<std::string, Vec3d>& posed,
                             const FacePose& pose, const std::map<std::pair<int, int>, Vec3d>& posed_controls) {
    Expression e;
    e.name = name;
    e.pose = pose;
    const double jaw = radians(pose.jaw_deg);
    for (const auto& [landmark, target] : posed) {
        // The jaw turns the rebuilt surface after the solve: the displacement is what is left
        // once the target is turned back.
        const Vec3d d = turned_by_jaw(neutral, landmark, target, -jaw) - neutral_point(neutral, landmark);
        // The direction of motion picks the derivatives: forward where it runs with u (w).
        const DerivativeFrame f0 = derivative_frame(neutral, landmark, true, true);
        EncodedDisplacement enc;
        enc.forward_u = d.dot(f0.su) >= 0;
        enc.forward_w = d.dot(f0.sw) >= 0;
        enc.abc = derivative_frame(neutral, landmark, enc.forward_u, enc.forward_w).encode(d);
        e.points[landmark] = enc;
    }
    const SplineSurface& s = neutral.fine_photographed;
    for (const auto& [ij, target] : posed_controls) {
        check_control(s, ij);
        e.controls[ij] = control_frame(neutral, ij.first, ij.second).encode(target - s.control(ij.first, ij.second));
    }
    return e;
}

Expression mixed_expression(const std::string& name, const std::vector<WeightedExpression>& parts) {
    Expression e;
    e.name = name;
    e.pose = blended_pose(parts);
    for (const WeightedExpression& we : parts) {
        for (const auto& [landmark, d] : we.expression->points) {
            auto [it, first] = e.points.emplace(landmark, d);
            if (first) it->second.abc = d.abc * we.weight;
            else it->second.abc += d.abc * we.weight;
        }
        for (const auto& [ij, abc] : we.expression->controls) e.controls.emplace(ij, Vec3d(0.0)).first->second += abc * we.weight;
    }
    return e;
}

FacePose blended_pose(const std::vector<WeightedExpression>& blend) {
    FacePose p;
    for (const WeightedExpression& we : blend) {
        const FacePose& q = we.expression->pose;
        const double w = we.weight;
        p.jaw_deg += w * q.jaw_deg;
        for (int k = 0; k < 2; ++k) {
            p.upper_lid_deg[k] += w * q.upper_lid_deg[k];
            p.lower_lid_deg[k] += w * q.lower_lid_deg[k];
            p.eye_yaw_deg[k] += w * q.eye_yaw_deg[k];
            p.eye_pitch_deg[k] += w * q.eye_pitch_deg[k];
        }
    }
    return p;
}

std::vector<Vec3d> skin_motion(const FaceSurface& neutral, const std::vector<WeightedExpression>& blend) {
    // Decoding is linear in (alpha, beta, gamma): sum each control point's weighted data first
    // (on the dense grid: a blend of the ARKit set moves some 10^5 entries), then decode each
    // moved control point once against its frame.
    const SplineSurface& s = neutral.fine_photographed;
    const size_t nu = size_t(s.nu());
    std::vector<Vec3d> sum;
    std::vector<char> moved;
    for (const WeightedExpression& we : blend) {
        if (we.weight == 0 || we.expression->controls.empty()) continue;
        if (sum.empty()) sum.assign(nu * size_t(s.nw()), Vec3d(0.0)), moved.assign(sum.size(), 0);
        for (const auto& [ij, abc] : we.expression->controls) {
            check_control(s, ij);
            const size_t k = size_t(ij.first) + nu * size_t(ij.second);
            sum[k] += abc * we.weight;
            moved[k] = 1;
        }
    }
    for (size_t k = 0; k < sum.size(); ++k)
        if (moved[k]) sum[k] = control_frame(neutral, int(k % nu), int(k / nu)).decode(sum[k]);
    return sum;
}

namespace {

// posed_points given the blend's skin_motion `all`.
std::vector<FeaturePoint> points_on_motion(const FaceSurface& neutral, const std::vector<FeaturePoint>& photographed,
                                           const std::vector<WeightedExpression>& blend, const std::vector<Vec3d>& all) {
    std::vector<FeaturePoint> out = photographed;
    // Where an expression moves control points but does not list a feature point, the point
    // rides on its dense motion (the solve would otherwise pin it where the photos put it).
    // Fixing points [S2.4] ride too: no expression lists them, but measured motion moves them
    // (a puffed upper lip carries the subnasale 0.6 cm forward), and held they dented the skin
    // (tools/bench --expression-truth, cheekPuff: mean error over the moving skin 0.123 of the
    // largest motion held, 0.104 riding). Linear, so one spline of the whole blend's motion
    // serves, less the motion of the (few) expressions that list the point.
    const std::optional<SplineSurface> dense = all.empty() ? std::nullopt : std::optional<SplineSurface>(skin_motion_spline(all));
    const FaceLayout& layout = face_layout();
    for (FeaturePoint& p : out) {
        Vec3d d;
        const bool listed = displacement(neutral, p.name, blend, d);
        bool rides = false;
        if (dense && p.name != "v" && find_landmark(p.name)) {
            const Vec2d uw = layout.node.at(p.name);
            Vec3d ride = dense->evaluate(uw.x, uw.y);
            for (const WeightedExpression& we : blend)  // those that list it move it themselves
                if (we.weight != 0 && !we.expression->controls.empty() && we.expression->points.count(p.name))
                    ride -= skin_motion_spline(skin_motion(neutral, {{we.expression, we.weight}})).evaluate(uw.x, uw.y);
            d += ride;
            rides = true;
        }
        if (!listed && !rides) continue;  // as the photos give it: weight 0 is neutral
        // A listed displacement is a point in space; riding alone, the point keeps the axes its
        // photos gave, so the skin moves exactly by the dense motion (the solve's corrections
        // are the neutral face's).
        if (listed) p.known = kKnownAll;
        p.position = neutral_point(neutral, p.name) + d;
    }
    return out;
}

}  // namespace

std::vector<FeaturePoint> posed_points(const FaceSurface& neutral, const std::vector<FeaturePoint>& photographed,
                                       const std::vector<WeightedExpression>& blend) {
    return points_on_motion(neutral, photographed, blend, skin_motion(neutral, blend));
}

FaceBuildInput posed_input(const FaceBuildInput& neutral_input, const FaceSurface& neutral,
                           const std::vector<WeightedExpression>& blend) {
    FaceBuildInput in = neutral_input;
    in.skin_motion = skin_motion(neutral, blend);
    in.points = points_on_motion(neutral, neutral_input.points, blend, in.skin_motion);
    in.pose = blended_pose(blend);
    return in;
}

}  // namespace kao
