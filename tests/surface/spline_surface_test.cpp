// SplineSurface [S3]: its Bezier patches are the surface, C2 across every border (also across the
// periodic seam), refinement is exact, and moving one control point leaves every patch outside its
// support bit-for-bit unchanged.
#include "surface/spline_surface.h"
#include <gtest/gtest.h>
#include <random>

namespace kao {
namespace {

SplineSurface random_surface(unsigned seed) {
    const QuarticSpline u({0.0, 0.5, 1.2, 2.0, 2.4, 3.0}, true), w({0.0, 0.3, 1.0, 1.5, 2.0}, false);
    SplineSurface s(u, w);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-1, 1);
    for (int j = 0; j < s.nw(); ++j)
        for (int i = 0; i < s.nu(); ++i) s.control(i, j) = Vec3d(d(rng), d(rng), d(rng));
    return s;
}

TEST(SplineSurface, PatchesAreTheSurface) {
    const SplineSurface s = random_surface(1);
    const auto patches = s.patches();
    const auto& bu = s.u().breaks();
    const auto& bw = s.w().breaks();
    for (int kw = 0; kw < s.w().spans(); ++kw)
        for (int ku = 0; ku < s.u().spans(); ++ku)
            for (double a : {0.0, 0.37, 1.0})
                for (double b : {0.0, 0.61, 1.0}) {
                    const double u = bu[size_t(ku)] + a * (bu[size_t(ku + 1)] - bu[size_t(ku)]);
                    const double w = bw[size_t(kw)] + b * (bw[size_t(kw + 1)] - bw[size_t(kw)]);
                    const BiquarticPatch& p = patches[size_t(ku + s.u().spans() * kw)];
                    EXPECT_LT((p.evaluate(a, b) - s.evaluate(u, w)).length(), 1e-12);
                }
}

TEST(SplineSurface, PatchesJoinC2AcrossEveryBorder) {
    const SplineSurface s = random_surface(2);
    const auto patches = s.patches();
    const int su = s.u().spans(), sw = s.w().spans();
    const auto& bu = s.u().breaks();
    const auto& bw = s.w().breaks();
    auto hu = [&](int k) { return bu[size_t(k + 1)] - bu[size_t(k)]; };
    auto hw = [&](int k) { return bw[size_t(k + 1)] - bw[size_t(k)]; };
    for (int kw = 0; kw < sw; ++kw)
        for (int ku = 0; ku < su; ++ku) {
            const BiquarticPatch& a = patches[size_t(ku + su * kw)];
            const int kn = (ku + 1) % su;  // across the u border (the periodic seam at the end)
            const BiquarticPatch& b = patches[size_t(kn + su * kw)];
            for (double t : {0.0, 0.4, 1.0}) {
                const PatchSample l = a.sample(1, t), r = b.sample(0, t);
                EXPECT_EQ(a.evaluate(1, t), b.evaluate(0, t));  // bit-identical border
                EXPECT_LT((l.pu / hu(ku) - r.pu / hu(kn)).length(), 1e-10);
                EXPECT_LT((l.puu / (hu(ku) * hu(ku)) - r.puu / (hu(kn) * hu(kn))).length(), 1e-8);
            }
            if (kw + 1 == sw) continue;
            const BiquarticPatch& c = patches[size_t(ku + su * (kw + 1))];
            for (double t : {0.0, 0.7, 1.0}) {
                const PatchSample l = a.sample(t, 1), r = c.sample(t, 0);
                EXPECT_EQ(a.evaluate(t, 1), c.evaluate(t, 0));
                EXPECT_LT((l.pw / hw(kw) - r.pw / hw(kw + 1)).length(), 1e-10);
                EXPECT_LT((l.pww / (hw(kw) * hw(kw)) - r.pww / (hw(kw + 1) * hw(kw + 1))).length(), 1e-8);
            }
        }
}

TEST(SplineSurface, RefinementIsExact) {
    const SplineSurface s = random_surface(3);
    const QuarticSpline fu({0.0, 0.25, 0.5, 1.2, 1.6, 2.0, 2.4, 3.0}, true), fw({0.0, 0.3, 0.6, 1.0, 1.5, 2.0}, false);
    const SplineSurface f = s.refined(fu, fw);
    for (double u = 0; u < 3.0; u += 0.13)
        for (double w = 0; w <= 2.0; w += 0.17) EXPECT_LT((f.evaluate(u, w) - s.evaluate(u, w)).length(), 1e-12);
}

TEST(SplineSurface, MovingOneControlPointChangesOnlyItsSupport) {
    SplineSurface s = random_surface(4);
    const auto before = s.patches();
    s.control(5, 3) += Vec3d(0.1, -0.2, 0.05);
    const auto after = s.patches();
    const int su = s.u().spans();
    int changed = 0;
    for (size_t k = 0; k < before.size(); ++k) {
        const bool same = before[k].net() == after[k].net();
        changed += !same;
        // Control point (5, 3) acts on spans whose active sets contain it: at most 3 x 3 patches.
        const int ku = int(k) % su, kw = int(k) / su;
        bool in_support = false;
        for (int a = 0; a < 5; ++a)
            for (int b = 0; b < 5; ++b) in_support |= s.u().active(ku, a) == 5 && s.w().active(kw, b) == 3;
        if (!in_support) {
            EXPECT_TRUE(same) << "patch " << k << " changed outside the support";
        }
    }
    EXPECT_GT(changed, 0);
    EXPECT_LE(changed, 9);
}

}  // namespace
}  // namespace kao

#include "surface/continuity.h"

namespace kao {
namespace {

TEST(Continuity, SplinePatchesMeasureC2AndABentBorderDoesNot) {
    const SplineSurface s = random_surface(7);
    const ContinuityMeasure m = measure_continuity(PatchNetwork(s.patches()), 1.0);
    EXPECT_GT(m.shared_borders, 0);
    EXPECT_LT(m.max_position_gap, 1e-12);
    EXPECT_LT(m.max_tangent_gap, 1e-6);
    EXPECT_LT(m.max_curvature_gap, 1e-6);
    // Bend one patch's row next to a border: still joined (same border points), no longer smooth.
    std::vector<BiquarticPatch> bent = s.patches();
    for (int r = 0; r < 5; ++r) bent[0].cp(r, 3) += Vec3d(0.05, 0.05, 0.05);
    const ContinuityMeasure b = measure_continuity(PatchNetwork(bent), 1.0);
    EXPECT_LT(b.max_position_gap, 1e-12);
    EXPECT_GT(b.max_tangent_gap, 1e-3);
    EXPECT_GT(b.max_curvature_gap, 1e-2);
}

}  // namespace
}  // namespace kao
