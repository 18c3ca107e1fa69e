// Expressions [S5.1-S5.2]: model independence (a scaled face gets exactly the scaled motion, a
// warped face a strongly correlated one), the authoring round trip, weight 0 is the neutral face
// bit for bit, blending is linear, and the jaw turns the chin on circles about its axis.
#include "expression/derivative_frame.h"
#include "expression/expression.h"
#include "face/face_layout.h"
#include "face/photo_reconstruction.h"
#include "support/synthetic_face.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

// The synthetic head with every landmark moved by `warp` (photos of the moved points).
template <class Warp>
FaceBuildInput warped_input(const Warp& warp) {
    std::map<std::string, Vec3d> world = test::synthetic_landmarks();
    for (auto& [name, p] : world) p = warp(p);
    return FaceBuildInput(reconstruct_points(test::photos_of(world), "face.json").points);
}

// A smile-like motion authored on `face`: the mouth corners out and up, the brows up.
std::map<std::string, Vec3d> smile_targets(const FaceSurface& face) {
    const double w = face.face_width;
    return {{"ch_l", face.landmark_point("ch_l", true) + Vec3d(0.025, 0.03, -0.01) * w},
            {"ch_r", face.landmark_point("ch_r", true) + Vec3d(-0.025, 0.03, -0.01) * w},
            {"sci_l", face.landmark_point("sci_l", true) + Vec3d(0, 0.02, 0) * w},
            {"li", face.landmark_point("li", true) + Vec3d(0, -0.005, 0.004) * w}};
}

// Each moved point's decoded displacement on `face`.
std::map<std::string, Vec3d> decoded(const FaceSurface& face, const Expression& e) {
    std::map<std::string, Vec3d> out;
    for (const auto& [name, d] : e.points)
        out.emplace(name, derivative_frame(face, name, d.forward_u, d.forward_w).decode(d.abc));
    return out;
}

TEST(Expression, AScaledFaceGetsExactlyTheScaledMotion) {
    const FaceSurface a = build_face_surface(test::synthetic_face_input());
    const double s = 1.7;
    const FaceSurface b = build_face_surface(warped_input([&](const Vec3d& p) { return p * s; }));
    const Expression e = encode_expression("smile", a, smile_targets(a), {});
    const auto da = decoded(a, e), db = decoded(b, e);
    for (const auto& [name, d] : da) EXPECT_LE((db.at(name) - d * s).length(), 1e-9 * a.face_width) << name;
}

TEST(Expression, AWarpedFaceGetsAStronglyCorrelatedMotion) {
    const FaceSurface a = build_face_surface(test::synthetic_face_input());
    // A smooth non-uniform warp: wider below, deeper at the top, a little sheared.
    const FaceSurface b = build_face_surface(warped_input([](const Vec3d& p) {
        return Vec3d(p.x * (1.15 - 1.5 * p.y), p.y * 1.05 + 0.2 * p.x * p.x, p.z * (1.1 + 1.2 * p.y) + 0.1 * p.y);
    }));
    const Expression e = encode_expression("smile", a, smile_targets(a), {});
    const auto da = decoded(a, e), db = decoded(b, e);
    double sab = 0, saa = 0, sbb = 0;
    for (const auto& [name, d] : da) {
        const Vec3d x = d / a.face_width, y = db.at(name) / b.face_width;
        sab += x.dot(y);
        saa += x.dot(x);
        sbb += y.dot(y);
    }
    EXPECT_GE(sab / std::sqrt(saa * sbb), 0.95);
}

TEST(Expression, EncodeThenApplyReproducesThePosedPoints) {
    const FaceBuildInput in = test::synthetic_face_input();
    const FaceSurface neutral = build_face_surface(in);
    const auto targets = smile_targets(neutral);
    const Expression e = encode_expression("smile", neutral, targets, {});
    const FaceSurface posed = build_face_surface(posed_input(in, neutral, {{&e, 1.0}}));
    for (const auto& [name, t] : targets) EXPECT_LE((posed.fit(name)->on_surface - t).length(), 1e-9 * neutral.face_width) << name;
    // Points the expression does not move stay where the photos put them.
    EXPECT_LE(posed.fit("prn")->residual, 1e-9 * neutral.face_width);
}

TEST(Expression, WeightZeroIsTheNeutralFaceBitForBit) {
    const FaceBuildInput in = test::synthetic_face_input();
    const FaceSurface neutral = build_face_surface(in);
    Expression e = encode_expression("smile", neutral, smile_targets(neutral), {});
    e.pose.jaw_deg = 10;
    e.pose.upper_lid_deg[0] = 15;
    const FacePatches a = neutral.patches(), b = build_face_surface(posed_input(in, neutral, {{&e, 0.0}})).patches();
    ASSERT_EQ(a.patches.size(), b.patches.size());
    for (size_t k = 0; k < a.patches.size(); ++k) ASSERT_EQ(a.patches[k].net(), b.patches[k].net()) << "patch " << k;
}

TEST(Expression, BlendsAreLinearInTheDataAndTheAngles) {
    const FaceSurface neutral = build_face_surface(test::synthetic_face_input());
    Expression e = encode_expression("smile", neutral, smile_targets(neutral), {});
    e.pose.jaw_deg = 10;
    e.pose.eye_yaw_deg[1] = -20;
    const FacePose p = blended_pose({{&e, 0.25}, {&e, 0.5}});
    EXPECT_DOUBLE_EQ(p.jaw_deg, 7.5);
    EXPECT_DOUBLE_EQ(p.eye_yaw_deg[1], -15);
    const std::vector<FeaturePoint> half = posed_points(neutral, {}, {{&e, 0.5}});
    EXPECT_TRUE(half.empty());  // only the given points are posed
    const FaceBuildInput in = test::synthetic_face_input();
    const auto at = [&](double w) {
        for (const FeaturePoint& q : posed_points(neutral, in.points, {{&e, w}}))
            if (q.name == "ch_l") return q.position;
        return Vec3d(0.0);
    };
    const Vec3d rest = neutral.landmark_point("ch_l", true);
    EXPECT_LE(((at(0.5) - rest) * 2.0 - (at(1.0) - rest)).length(), 1e-12);
}

TEST(Expression, TheJawTurnsTheChinOnCirclesAboutItsAxis) {
    FaceBuildInput in = test::synthetic_face_input();
    const FaceSurface neutral = build_face_surface(in);
    in.pose.jaw_deg = 15;
    const FaceSurface open = build_face_surface(in);
    const Vec3d axis = neutral.jaw.direction.normalized();
    for (const std::string name : {"pg", "gn", "me"}) {
        const Vec3d a = neutral.landmark_point(name) - neutral.jaw.point, b = open.landmark_point(name) - neutral.jaw.point;
        const Vec3d pa = a - axis * a.dot(axis), pb = b - axis * b.dot(axis);
        EXPECT_NEAR(pa.length(), pb.length(), 1e-9 * neutral.face_width) << name;
        EXPECT_NEAR(std::acos(std::clamp(pa.normalized().dot(pb.normalized()), -1.0, 1.0)), 15 * kPi / 180, 1e-9) << name;
        EXPECT_LT(b.y, a.y) << name;  // down
    }
    // The forehead does not move.
    EXPECT_EQ(neutral.landmark_point("g"), open.landmark_point("g"));
}

TEST(Expression, ControlPointsMoveAndScaleWithTheFace) {
    const FaceBuildInput in = test::synthetic_face_input();
    const FaceSurface a = build_face_surface(in);
    // A control point on the cheek, clear of the fixing nose points (which the solve holds, and
    // with them the control points they rest on).
    std::pair<int, int> cp{0, 1};
    double best = 1e300;
    for (int j = 1; j < a.fine.nw(); ++j)
        for (int i = 0; i < a.fine.nu(); ++i) {
            const double du = a.fine.u().greville(i) - 0.62, dw = a.fine.w().greville(j) - 0.47;
            if (du * du + dw * dw < best) best = du * du + dw * dw, cp = {i, j};
        }
    const Vec3d d = Vec3d(0.004, -0.002, 0.003) * a.face_width;
    const Expression e = encode_expression("nudge", a, {}, {}, {{cp, a.fine_photographed.control(cp.first, cp.second) + d}});
    ASSERT_EQ(e.controls.size(), 1u);
    // On the authoring face: the control point lands where the posed file put it.
    const FaceSurface posed = build_face_surface(posed_input(in, a, {{&e, 1.0}}));
    EXPECT_LE((posed.fine.control(cp.first, cp.second) - (a.fine.control(cp.first, cp.second) + d)).length(), 1e-9 * a.face_width);
    // On a face twice the size: twice the motion.
    const FaceSurface b = build_face_surface(warped_input([](const Vec3d& p) { return p * 2.0; }));
    const Vec3d db = control_frame(b, cp.first, cp.second).decode(e.controls.at(cp));
    EXPECT_LE((db - d * 2.0).length(), 1e-9 * a.face_width);
}

// Dense deformation data [S2.4]: a smooth bump of control-point motion over the left cheek,
// with no feature point listed. The skin there moves by it, the feature points on it ride along
// (so the solve does not pin them back), the surface still passes through every posed point, the
// fixing nose points and the far side of the head stay put.
TEST(Expression, DenseMotionMovesTheSkinAndTheFeaturePointsOnIt) {
    const FaceBuildInput in = test::synthetic_face_input();
    const FaceSurface a = build_face_surface(in);
    const SplineSurface& s = a.fine_photographed;
    const Vec2d zy = face_layout().node.at("zy_l");
    std::map<std::pair<int, int>, Vec3d> targets;
    const Vec3d lift = Vec3d(0.01, 0.03, 0.01) * a.face_width;
    for (int j = 1; j < s.nw(); ++j)
        for (int i = 0; i < s.nu(); ++i) {
            const double du = (s.u().greville(i) - zy.x) / 0.06, dw = (s.w().greville(j) - zy.y) / 0.08;
            const double r2 = du * du + dw * dw;
            if (r2 < 1) targets[{i, j}] = s.control(i, j) + lift * ((1 - r2) * (1 - r2));
        }
    ASSERT_GT(targets.size(), 20u);
    const Expression e = encode_expression("cheek", a, {}, {}, targets);
    const FaceBuildInput posed_in = posed_input(in, a, {{&e, 1.0}});
    const FaceSurface b = build_face_surface(posed_in);
    // The cheek's landmark moved with its skin, by the dense motion at its node.
    const Vec3d moved = b.landmark_point("zy_l", true) - a.landmark_point("zy_l", true);
    EXPECT_GT(moved.length(), 0.5 * lift.length());
    EXPECT_LT((moved - lift).length(), 0.5 * lift.length());
    // Through every posed point, exactly.
    for (const FeatureFit& f : b.fits) EXPECT_LT(f.residual, 1e-9 * a.face_width) << f.name;
    // Fixing points and the far side stay.
    for (const char* name : {"prn", "sn", "zy_r", "op"})
        EXPECT_LT((b.landmark_point(name, true) - a.landmark_point(name, true)).length(), 1e-12 * a.face_width) << name;
    // The skin between: control points of the bump, away from the feature points' supports, moved
    // by their own motion.
    const auto& [ij, target] = *targets.begin();
    EXPECT_GT((b.fine_photographed.control(ij.first, ij.second) - s.control(ij.first, ij.second)).length(), 0.0);
    // Half the weight, half the motion (linear).
    const FaceSurface h = build_face_surface(posed_input(in, a, {{&e, 0.5}}));
    const Vec3d half = h.landmark_point("zy_l", true) - a.landmark_point("zy_l", true);
    EXPECT_LT((half * 2.0 - moved).length(), 1e-9 * a.face_width);
}

TEST(Expression, GazeTurnsTheEyeballs) {
    FaceBuildInput in = test::synthetic_face_input();
    in.pose.eye_yaw_deg[0] = 20;
    in.pose.eye_pitch_deg[1] = -10;
    const FaceSurface f = build_face_surface(in);
    EXPECT_NEAR(std::atan2(f.eyes[0].forward.x, f.eyes[0].forward.z), 20 * kPi / 180, 1e-12);
    EXPECT_NEAR(std::asin(f.eyes[1].forward.y), -10 * kPi / 180, 1e-12);
}

}  // namespace
}  // namespace kao
