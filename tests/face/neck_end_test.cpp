// The neck's end [S3.1]: below the ring through the four neck landmarks, the fitted head's net is
// a tube no wider than the neck, instead of the shelf and fold that the head model's shoulders
// bent the last rows into, and it is closed: its last row is one point, level with the row before
// it, a flat bottom below the ring (the open end let a camera below the chin see into the head).
#include "face/neck_end.h"
#include "face/face_head.h"
#include "face/face_layout.h"
#include "io/head_model_file.h"
#include "support/model_points.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>

namespace kao {
namespace {

TEST(NeckEnd, TheRingPassesThroughTheMeanOfItsPointsAndFacesUpTheNeck) {
    const NeckRing r = neck_ring({0, -2, 1}, {0, -1, -1}, {1, -1.5, 0}, {-1, -1.5, 0});
    EXPECT_GT(r.normal.y, 0.0);
    EXPECT_NEAR(r.normal.length(), 1.0, 1e-12);
    EXPECT_NEAR(r.height({0, -1.5, 0}), 0.0, 1e-12);
    EXPECT_NEAR(r.height({0, -2, 1}), 0.0, 1e-12);  // the plane holds all four here
    EXPECT_LT(r.height({0, -3, 0}), 0.0);
    EXPECT_THROW(neck_ring({0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {-1, 0, 0}), std::invalid_argument);
}

// The row index of the last control row at or above w.
int last_row_above(const SplineSurface& s, double w) {
    int j = 0;
    while (j + 1 < s.nw() && s.w().greville(j + 1) <= w) ++j;
    return j;
}

TEST(NeckEnd, TheFittedHeadsNeckEndsClosedInALevelBottomNoWiderThanTheRing) {
    const std::vector<FeaturePoint> points = test::model_neutral_points();
    FaceParameters params;
    const auto head = fit_face_head(*shared_head_model(), points, params);
    const SplineSurface& net = head->net;
    auto at = [&](const char* name) {
        for (const FeaturePoint& p : points)
            if (p.name == name) return p.position;
        return Vec3d(0.0);
    };
    const NeckRing ring = neck_ring(at("nk_f"), at("nk_b"), at("nk_l"), at("nk_r"));
    const int last = last_row_above(net, face_layout().node.at("nk_f").y);
    ASSERT_LT(last + 2, net.nw()) << "the layout has rows below the neck's ring";
    // The cut: every control point of the last row at one height below the ring.
    const int end = net.nw() - 1;
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i < net.nu(); ++i) {
        lo = std::min(lo, ring.height(net.control(i, end)));
        hi = std::max(hi, ring.height(net.control(i, end)));
    }
    Vec3d centre(0.0);
    for (int i = 0; i < net.nu(); ++i) centre += net.control(i, last) / double(net.nu());
    double ring_reach = 0;  // the ring row's farthest point from the neck's axis
    auto off_axis = [&](const Vec3d& p) {
        const Vec3d d = p - centre;
        return (d - ring.normal * d.dot(ring.normal)).length();
    };
    for (int i = 0; i < net.nu(); ++i) ring_reach = std::max(ring_reach, off_axis(net.control(i, last)));
    const double spread_at_ring = [&] {
        double a = 1e300, b = -1e300;
        for (int i = 0; i < net.nu(); ++i) a = std::min(a, ring.height(net.control(i, last))), b = std::max(b, ring.height(net.control(i, last)));
        return b - a;
    }();
    EXPECT_LT(hi, 0.0) << "the bottom is below the ring";
    EXPECT_LE(hi - lo, spread_at_ring + 1e-9) << "the bottom is as level as the ring row is";
    // Closed: the last row is one point, and the row before it lies level with it (the bottom's
    // tangent plane at the pole is the ring's: G1 there).
    for (int i = 1; i < net.nu(); ++i) EXPECT_EQ(net.control(i, end), net.control(0, end)) << "column " << i;
    for (int i = 0; i < net.nu(); ++i)
        EXPECT_NEAR(ring.height(net.control(i, end - 1)), ring.height(net.control(0, end)), 1e-9) << "column " << i;
    // Below the ring nothing flares out past the ring row (the model's shoulders did, by several cm).
    for (int j = last + 1; j < net.nw(); ++j)
        for (int i = 0; i < net.nu(); ++i) EXPECT_LE(off_axis(net.control(i, j)), ring_reach + 1e-9) << "row " << j << " column " << i;
}

}  // namespace
}  // namespace kao
