// Continuity measures [S3.4]: a border named G1 is measured by its tangent planes only (and
// counted apart from the C2 ones); a curvature jump shows on a C2 border, a kink on a G1 one.
#include "surface/continuity.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

// Two unit patches side by side in the plane z = 0 (the second over x in [1, 2]); `lift2` and
// `lift1` raise the second patch's columns 2 and 1 out of the plane.
std::vector<BiquarticPatch> two_patches(double lift2, double lift1) {
    BiquarticPatch a, b;
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) {
            a.cp(i, j) = Vec3d(i / 4.0, j / 4.0, 0);
            b.cp(i, j) = Vec3d(1 + i / 4.0, j / 4.0, i == 2 ? lift2 : i == 1 ? lift1 : 0);
        }
    return {a, b};
}

const std::vector<EdgeRef> kTheBorder = {{0, PatchEdge::U1}};

TEST(Continuity, AG1BorderIsCountedApartAndMeasuredByItsTangentPlanes) {
    const PatchNetwork net(two_patches(0.2, 0.0));  // tangent plane continuous, curvature jumps
    const ContinuityMeasure as_c2 = measure_continuity(net, 1.0);
    EXPECT_EQ(as_c2.shared_borders, 1);
    EXPECT_EQ(as_c2.g1_borders, 0);
    EXPECT_GT(as_c2.max_curvature_gap, 0.5);
    const ContinuityMeasure as_g1 = measure_continuity(net, 1.0, kTheBorder);
    EXPECT_EQ(as_g1.shared_borders, 0);
    EXPECT_EQ(as_g1.g1_borders, 1);
    EXPECT_LE(as_g1.max_g1_tangent_gap, 1e-7);
    EXPECT_EQ(as_g1.max_curvature_gap, 0.0);  // not asked of a G1 border
    EXPECT_EQ(as_g1.max_tangent_gap, 0.0);
}

TEST(Continuity, AKinkAcrossAG1BorderShowsAsItsTangentGap) {
    const PatchNetwork net(two_patches(0.0, 0.1));  // the cross tangent leaves the plane
    const ContinuityMeasure m = measure_continuity(net, 1.0, kTheBorder);
    EXPECT_EQ(m.g1_borders, 1);
    EXPECT_GT(m.max_g1_tangent_gap, 0.3);  // atan(0.1 / 0.25) = 0.38 rad
}

}  // namespace
}  // namespace kao
