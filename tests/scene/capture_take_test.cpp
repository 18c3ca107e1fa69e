// CaptureTake and its place in a FaceAnimation: linear between samples, held outside them; a
// shot's fractional frames land on the take's clock; the take's weights drive arkit/<name> and
// a key on the same name adds to them.
#include "scene/capture_take.h"
#include "scene/face_animation.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

const size_t kJaw = size_t(arkit_shape_index("jawOpen"));

// Two samples a tenth of a second apart: jawOpen 0.2 -> 0.6, head yaw 0 -> 10 degrees.
std::shared_ptr<CaptureTake> two_samples(double t0) {
    auto take = std::make_shared<CaptureTake>();
    CaptureSample a, b;
    a.seconds = t0;
    b.seconds = t0 + 0.1;
    a.weights[kJaw] = 0.2;
    b.weights[kJaw] = 0.6;
    b.angles.head_yaw_deg = 10;
    b.angles.eye_pitch_deg[1] = -4;
    take->samples = {a, b};
    take->has_curve[kJaw] = true;
    return take;
}

TEST(TakeSampling, LinearBetweenSamplesHeldOutside) {
    const auto take = two_samples(5.0);
    EXPECT_NEAR(take->sample(5.025).weights[kJaw], 0.3, 1e-12);
    EXPECT_NEAR(take->sample(5.075).angles.head_yaw_deg, 7.5, 1e-9);
    EXPECT_NEAR(take->sample(5.05).angles.eye_pitch_deg[1], -2, 1e-9);
    EXPECT_DOUBLE_EQ(take->sample(4.0).weights[kJaw], 0.2);
    EXPECT_DOUBLE_EQ(take->sample(9.0).weights[kJaw], 0.6);
    EXPECT_EQ(arkit_shape_names().size(), 52u);
    EXPECT_EQ(arkit_shape_names()[0], "eyeBlinkLeft");
    EXPECT_EQ(arkit_expression_name(kJaw), "arkit/jawOpen");
}

TEST(TakeSampling, FractionalShotFramesFallBetweenSamplesAndKeysAdd) {
    FaceAnimation a;
    ShotTake t;
    t.take = two_samples(3600.0);
    t.origin_seconds = 3600.0;  // frame 10 is the take's first sample
    t.first_frame = 10;
    t.shot_rate = FrameRate{40, 1};
    t.driven = {kJaw};
    a.take = t;
    // Frame 11.5 is 1.5 / 40 = 0.0375 s in: jawOpen 0.2 + 0.4 * 0.375.
    EXPECT_NEAR(a.weights_at(11.5).at("arkit/jawOpen"), 0.35, 1e-12);
    EXPECT_NEAR(a.take_angles(12.0)->head_yaw_deg, 5.0, 1e-9);
    a.channels.push_back({"arkit/jawOpen", {{1, 0.25, KeyInterpolation::Hold}}});
    a.channels.push_back({"smile", {{1, 0.5, KeyInterpolation::Hold}}});
    const auto w = a.weights_at(11.5);
    EXPECT_NEAR(w.at("arkit/jawOpen"), 0.35 + 0.25, 1e-12);
    EXPECT_DOUBLE_EQ(w.at("smile"), 0.5);
    EXPECT_EQ(w.count("arkit/mouthSmileLeft"), 0u);  // a curve the face does not drive
    EXPECT_FALSE(FaceAnimation().take_angles(1));
}

}  // namespace
}  // namespace kao
