// Face animation [S5.3]: keys are hit exactly; hold, linear, smooth and C1 curve interpolation
// between them; speech visemes peak at their frames and overlap their neighbours; the gaze turns
// the eyes toward its target.
#include "scene/face_animation.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

WeightChannel channel(KeyInterpolation interp) {
    return {"smile", {{1, 0.0, interp}, {11, 1.0, interp}, {21, 0.5, interp}, {31, 0.8, interp}}};
}

TEST(FaceAnimation, KeysAreHitExactlyWhateverTheInterpolation) {
    for (KeyInterpolation i : {KeyInterpolation::Hold, KeyInterpolation::Linear, KeyInterpolation::Smooth, KeyInterpolation::Curve}) {
        const WeightChannel c = channel(i);
        for (const WeightKey& k : c.keys) EXPECT_EQ(c.at(k.frame), k.weight) << int(i) << " at " << k.frame;
        EXPECT_EQ(c.at(-5), 0.0);   // before the first key: held
        EXPECT_EQ(c.at(100), 0.8);  // after the last
    }
}

TEST(FaceAnimation, EachInterpolationBetweenKeys) {
    EXPECT_EQ(channel(KeyInterpolation::Hold).at(10.9), 0.0);
    EXPECT_DOUBLE_EQ(channel(KeyInterpolation::Linear).at(3.5), 0.25);
    const WeightChannel smooth = channel(KeyInterpolation::Smooth);
    EXPECT_DOUBLE_EQ(smooth.at(6), 0.5);           // symmetric ease
    EXPECT_LT(smooth.at(2), 0.1 * 0.5);            // slow out of the key
    EXPECT_NEAR(smooth.at(1.001), 0.0, 1e-5);      // zero slope at the key
    // The curve is C1 at an inner key: equal slopes from both sides, and not flat there.
    const WeightChannel curve = channel(KeyInterpolation::Curve);
    const double h = 1e-5, left = (curve.at(21) - curve.at(21 - h)) / h, right = (curve.at(21 + h) - curve.at(21)) / h;
    EXPECT_NEAR(left, right, 1e-4);
    EXPECT_GT(std::abs(left), 1e-3);
}

TEST(FaceAnimation, VisemesPeakAtTheirFramesAndOverlapTheirNeighbours) {
    FaceAnimation a;
    a.speech = {{10, "a"}, {14, "i"}, {30, "m"}, {40, "-"}};
    auto w = [&](double f, const std::string& e) {
        const auto m = a.weights_at(f);
        const auto it = m.find(e);
        return it == m.end() ? 0.0 : it->second;
    };
    EXPECT_EQ(w(10, "vowel_a"), 1.0);
    EXPECT_EQ(w(14, "vowel_i"), 1.0);
    EXPECT_EQ(w(14, "vowel_a"), 0.0);
    EXPECT_EQ(w(30, "closed_mbp"), 1.0);
    // Between two visemes both act (co-articulation) and hand over smoothly.
    EXPECT_GT(w(12, "vowel_a"), 0.1);
    EXPECT_GT(w(12, "vowel_i"), 0.1);
    EXPECT_NEAR(w(12, "vowel_a") + w(12, "vowel_i"), 1.0, 1e-12);
    // Far from any viseme nothing; the rest viseme ends the closure.
    EXPECT_EQ(w(22, "vowel_i"), 0.0);
    EXPECT_EQ(w(40, "closed_mbp"), 0.0);
    EXPECT_FALSE(viseme_expression("x"));
}

TEST(FaceAnimation, TheGazeLooksAtItsTarget) {
    Eyeball eyes[2];
    eyes[0].center = Vec3d(0.03, 0, 0);
    eyes[1].center = Vec3d(-0.03, 0, 0);
    FacePose pose;
    const Vec3d target(0.3, 0.2, 1.0);
    look_at(pose, eyes, target);
    for (int k = 0; k < 2; ++k) {
        const double yaw = pose.eye_yaw_deg[k] * kPi / 180, pitch = pose.eye_pitch_deg[k] * kPi / 180;
        const Vec3d forward(std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch));
        EXPECT_NEAR(forward.dot((target - eyes[k].center).normalized()), 1.0, 1e-12) << k;
    }
    // Beyond the eye's range: held at the limit.
    look_at(pose, eyes, Vec3d(10, 0, 0.1));
    EXPECT_EQ(pose.eye_yaw_deg[0], 45.0);
    // Keys: held before the first, eased between, the camera where it is then.
    FaceAnimation a;
    a.gaze = {{1, false, Vec3d(1, 0, 0)}, {11, true, {}}};
    EXPECT_EQ(*a.gaze_target(0, Vec3d(0, 0, 5)), Vec3d(1, 0, 0));
    EXPECT_EQ(*a.gaze_target(11, Vec3d(0, 0, 5)), Vec3d(0, 0, 5));
    EXPECT_EQ(*a.gaze_target(6, Vec3d(0, 0, 4)), Vec3d(0.5, 0, 2));
}

}  // namespace
}  // namespace kao
