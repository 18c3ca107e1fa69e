// The bicubic comparison [S3.5, Fig. 12]: over a C2 network the Ferguson patches keep the corners,
// their derivatives, every border and tangent plane (G1), while the curvature jumps across borders.
#include "surface/bicubic_comparison.h"
#include "surface/continuity.h"
#include "surface/spline_surface.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

// A wobbly vase: closed around u, open along w, uneven spans; C2 by construction.
SplineSurface vase() {
    const QuarticSpline u({0.0, 0.7, 1.5, 2.0, 2.8, 3.6, 4.0}, true), w({0.0, 0.4, 1.0, 1.3, 2.0}, false);
    SplineSurface s(u, w);
    for (int j = 0; j < s.nw(); ++j)
        for (int i = 0; i < s.nu(); ++i) {
            const double a = 2 * kPi * u.greville(i) / 4.0, h = w.greville(j);
            const double r = 1.0 + 0.3 * std::sin(2.5 * h) + 0.1 * std::cos(3 * a + h);
            s.control(i, j) = Vec3d(r * std::cos(a), h, r * std::sin(a));
        }
    return s;
}

std::vector<BiquarticPatch> comparison_of(const std::vector<BiquarticPatch>& patches) {
    std::vector<BiquarticPatch> out;
    for (const BiquarticPatch& p : patches) out.push_back(bicubic_comparison(p));
    return out;
}

TEST(BicubicComparison, KeepsCornersAndCornerDerivatives) {
    const auto patches = vase().patches();
    for (const BiquarticPatch& p : patches) {
        const BiquarticPatch c = bicubic_comparison(p);
        for (int i : {0, 4})
            for (int j : {0, 4}) EXPECT_EQ(c.cp(i, j), p.cp(i, j));
        for (double u : {0.0, 1.0})
            for (double w : {0.0, 1.0}) {
                const PatchSample a = p.sample(u, w), b = c.sample(u, w);
                EXPECT_LT((a.pu - b.pu).length(), 1e-12);
                EXPECT_LT((a.pw - b.pw).length(), 1e-12);
                EXPECT_LT(b.puw.length(), 1e-12);  // zero twist
            }
    }
}

TEST(BicubicComparison, IsTheCubicThroughItsCornerData) {
    // Degree elevation is exact, so the comparison's borders are cubic: their fourth differences vanish.
    const BiquarticPatch c = bicubic_comparison(vase().patches()[3]);
    for (int e = 0; e < 4; ++e) {
        const auto q = c.edge_curve(PatchEdge(e));
        const Vec3d fourth = q[4] - q[3] * 4.0 + q[2] * 6.0 - q[1] * 4.0 + q[0];
        EXPECT_LT(fourth.length(), 1e-12);
    }
}

TEST(BicubicComparison, JoinsG1ButNotC2) {
    const auto patches = vase().patches();
    const ContinuityMeasure c2 = measure_continuity(PatchNetwork(patches), 2.0);
    const ContinuityMeasure g1 = measure_continuity(PatchNetwork(comparison_of(patches)), 2.0);
    EXPECT_GT(c2.shared_borders, 0);
    EXPECT_EQ(g1.shared_borders, c2.shared_borders);  // every border still shared
    EXPECT_LT(c2.max_curvature_gap, 1e-6);
    EXPECT_LT(g1.max_position_gap, 1e-12);
    // Tangent planes agree to rounding; acos near 1 resolves angles only to about 1e-8 rad.
    EXPECT_LT(g1.max_tangent_gap, 1e-6);
    EXPECT_GT(g1.max_curvature_gap, 1e-2);
    EXPECT_GT(g1.max_curvature_gap, 1e4 * c2.max_curvature_gap);
}

}  // namespace
}  // namespace kao
