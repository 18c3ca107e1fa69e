// KeyframeTrack: glTF's three interpolations, held ends, shortest-path slerp, and CUBICSPLINE
// tangents per second (a cubic with its exact derivatives as tangents comes back exactly).
#include "scene/keyframe_track.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

constexpr double kPi = 3.14159265358979323846;

KeyframeTrack vector_track(TrackInterpolation interpolation) {
    KeyframeTrack k;
    k.interpolation = interpolation;
    k.times = {0.0, 1.0, 3.0};
    k.values = {0, 0, 0, 2, 4, 6, 2, 0, 10};
    return k;
}

TEST(KeyframeTrack, LinearMixesWithinEachSpanAndHoldsTheEnds) {
    const KeyframeTrack k = vector_track(TrackInterpolation::Linear);
    const auto a = k.at(0.25), b = k.at(2.0), before = k.at(-5), after = k.at(9);
    EXPECT_DOUBLE_EQ(a[0], 0.5);
    EXPECT_DOUBLE_EQ(a[1], 1.0);
    EXPECT_DOUBLE_EQ(a[2], 1.5);
    EXPECT_DOUBLE_EQ(b[0], 2.0);  // halfway from (2, 4, 6) to (2, 0, 10)
    EXPECT_DOUBLE_EQ(b[1], 2.0);
    EXPECT_DOUBLE_EQ(b[2], 8.0);
    EXPECT_DOUBLE_EQ(before[0], 0.0);
    EXPECT_DOUBLE_EQ(after[2], 10.0);
}

TEST(KeyframeTrack, StepHoldsEachKeyUntilTheNext) {
    const KeyframeTrack k = vector_track(TrackInterpolation::Step);
    EXPECT_DOUBLE_EQ(k.at(0.99)[1], 0.0);
    EXPECT_DOUBLE_EQ(k.at(1.0)[1], 4.0);
    EXPECT_DOUBLE_EQ(k.at(2.99)[1], 4.0);
    EXPECT_DOUBLE_EQ(k.at(3.0)[1], 0.0);
}

// A unit quaternion (x, y, z, w) turning `deg` about +Y.
std::array<double, 4> about_y(double deg) {
    const double h = deg * kPi / 360.0;
    return {0, std::sin(h), 0, std::cos(h)};
}

TEST(KeyframeTrack, RotationSlerpsTheShortWay) {
    KeyframeTrack k;
    k.rotation = true;
    k.times = {0.0, 2.0};
    const auto q0 = about_y(0), q1 = about_y(90);
    // The second key stored negated (-q is the same rotation): slerp must still take the 90° arc.
    k.values = {q0[0], q0[1], q0[2], q0[3], -q1[0], -q1[1], -q1[2], -q1[3]};
    for (double t : {0.5, 1.0, 1.5}) {
        const auto q = k.at(t), expected = about_y(45.0 * t);
        const double dot = q[0] * expected[0] + q[1] * expected[1] + q[2] * expected[2] + q[3] * expected[3];
        EXPECT_NEAR(std::abs(dot), 1.0, 1e-12) << "t " << t;
    }
}

TEST(KeyframeTrack, CubicSplineUsesTheFilesTangentsPerSecond) {
    // x(t) = t^3 with keys at t = 0, 1, 3: value t^3, in- and out-tangents 3 t^2 (per second), so
    // the Hermite spline is x itself even over the span of two seconds.
    KeyframeTrack k;
    k.interpolation = TrackInterpolation::CubicSpline;
    k.times = {0.0, 1.0, 3.0};
    for (double t : k.times) {
        const double x = t * t * t, dx = 3 * t * t;
        k.values.insert(k.values.end(), {dx, 0, 0, x, 0, 0, dx, 0, 0});
    }
    for (double t : {0.5, 1.0, 1.7, 2.5}) EXPECT_NEAR(k.at(t)[0], t * t * t, 1e-12) << "t " << t;
}

}  // namespace
}  // namespace kao
