// BiquarticPatch against closed forms: flat nets, degree elevation, subdivision, derivatives [S3].
#include "surface/biquartic_patch.h"
#include "support/patches.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

double cubic_bernstein(int i, double t) {
    const double s = 1 - t;
    const double c[4] = {s * s * s, 3 * t * s * s, 3 * t * t * s, t * t * t};
    return c[i];
}

Vec3d eval_bicubic(const std::array<Vec3d, 16>& n, double u, double w) {
    Vec3d p(0.0);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) p += n[i + 4 * j] * (cubic_bernstein(i, u) * cubic_bernstein(j, w));
    return p;
}

TEST(BiquarticPatch, BilinearNetIsTheBilinearSurface) {
    const Vec3d a(0, 0, 0), b(2, 0, 1), c(2, 3, 0), d(0, 3, 2);
    BiquarticPatch p;
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) {
            const double u = i / 4.0, w = j / 4.0;
            p.cp(i, j) = a * ((1 - u) * (1 - w)) + b * (u * (1 - w)) + c * (u * w) + d * ((1 - u) * w);
        }
    for (double u : {0.0, 0.13, 0.5, 0.77, 1.0})
        for (double w : {0.0, 0.31, 0.5, 0.9, 1.0}) {
            const PatchSample s = p.sample(u, w);
            const Vec3d expect = a * ((1 - u) * (1 - w)) + b * (u * (1 - w)) + c * (u * w) + d * ((1 - u) * w);
            EXPECT_NEAR((s.p - expect).length(), 0.0, 1e-13);
            EXPECT_NEAR((s.pu - ((b - a) * (1 - w) + (c - d) * w)).length(), 0.0, 1e-12);
            EXPECT_NEAR((s.pw - ((d - a) * (1 - u) + (c - b) * u)).length(), 0.0, 1e-12);
            EXPECT_NEAR(s.puu.length(), 0.0, 1e-12);
            EXPECT_NEAR(s.pww.length(), 0.0, 1e-12);
            EXPECT_NEAR((s.puw - (a - b + c - d)).length(), 0.0, 1e-12);
        }
}

TEST(BiquarticPatch, FlatNetHasConstantNormal) {
    BiquarticPatch p;
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) p.cp(i, j) = Vec3d(i * 0.25 + 0.05 * j * j, j * 0.25, 1.5);
    for (double u : {0.0, 0.4, 1.0})
        for (double w : {0.0, 0.6, 1.0}) EXPECT_NEAR((p.normal(u, w) - Vec3d(0, 0, 1)).length(), 0.0, 1e-12);
}

TEST(BiquarticPatch, DegreeElevatedBicubicIsTheSameSurface) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> d(-2.0, 2.0);
    std::array<Vec3d, 16> net;
    for (auto& c : net) c = Vec3d(d(rng), d(rng), d(rng));
    const BiquarticPatch p = BiquarticPatch::from_bicubic(net);
    for (int a = 0; a <= 10; ++a)
        for (int b = 0; b <= 10; ++b) {
            const double u = a / 10.0, w = b / 10.0;
            EXPECT_LT((p.evaluate(u, w) - eval_bicubic(net, u, w)).length(), 1e-12) << u << "," << w;
        }
    // The corners are the bicubic net's corners exactly.
    EXPECT_EQ(p.cp(0, 0), net[0]);
    EXPECT_EQ(p.cp(4, 4), net[15]);
}

TEST(BiquarticPatch, SubdivisionHalvesReproduceTheSurface) {
    const BiquarticPatch p = test::random_patch(11);
    for (double t : {0.5, 0.3, 0.81}) {
        const auto [l, r] = p.split_u(t);
        const auto [b, a] = p.split_w(t);
        for (int k = 0; k <= 8; ++k)
            for (int m = 0; m <= 8; ++m) {
                const double s = k / 8.0, w = m / 8.0;
                EXPECT_LT((l.evaluate(s, w) - p.evaluate(s * t, w)).length(), 1e-12);
                EXPECT_LT((r.evaluate(s, w) - p.evaluate(t + s * (1 - t), w)).length(), 1e-12);
                EXPECT_LT((b.evaluate(w, s) - p.evaluate(w, s * t)).length(), 1e-12);
                EXPECT_LT((a.evaluate(w, s) - p.evaluate(w, t + s * (1 - t))).length(), 1e-12);
            }
    }
    const BiquarticPatch sub = p.sub_patch(0.2, 0.7, 0.1, 0.45);
    for (double s : {0.0, 0.33, 1.0})
        for (double w : {0.0, 0.5, 1.0})
            EXPECT_LT((sub.evaluate(s, w) - p.evaluate(0.2 + 0.5 * s, 0.1 + 0.35 * w)).length(), 1e-12);
}

TEST(BiquarticPatch, DerivativesMatchFiniteDifferences) {
    const BiquarticPatch p = test::random_patch(3);
    const double h = 1e-5;
    for (double u : {0.2, 0.5, 0.7})
        for (double w : {0.1, 0.6, 0.9}) {
            const PatchSample s = p.sample(u, w);
            const Vec3d fu = (p.evaluate(u + h, w) - p.evaluate(u - h, w)) / (2 * h);
            const Vec3d fw = (p.evaluate(u, w + h) - p.evaluate(u, w - h)) / (2 * h);
            EXPECT_LT((s.pu - fu).length(), 1e-8);
            EXPECT_LT((s.pw - fw).length(), 1e-8);
            const PatchSample a = p.sample(u + h, w), b = p.sample(u - h, w);
            EXPECT_LT((s.puu - (a.pu - b.pu) / (2 * h)).length(), 1e-6);
            EXPECT_LT((s.puw - (a.pw - b.pw) / (2 * h)).length(), 1e-6);
            const PatchSample c = p.sample(u, w + h), e = p.sample(u, w - h);
            EXPECT_LT((s.pww - (c.pw - e.pw) / (2 * h)).length(), 1e-6);
            EXPECT_NEAR(p.normal(u, w).dot(s.pu), 0.0, 1e-12);
            EXPECT_NEAR(p.normal(u, w).dot(s.pw), 0.0, 1e-12);
        }
}

TEST(BiquarticPatch, TangentsAreTheSamplesFirstDerivativesBitForBit) {
    // normal() uses tangents(); the render's shading normals must not move by a bit.
    const BiquarticPatch p = test::random_patch(5);
    for (double u : {0.0, 0.31, 1.0})
        for (double w : {0.0, 0.77, 1.0}) {
            const PatchSample s = p.sample(u, w);
            const auto [pu, pw] = p.tangents(u, w);
            EXPECT_EQ(pu, s.pu);
            EXPECT_EQ(pw, s.pw);
        }
}

TEST(BiquarticPatch, CollapsedEdgeStillHasANormal) {
    // A net whose w = 0 edge collapses to one point (a pole): the normal there is the limit.
    BiquarticPatch p;
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) {
            const double r = j / 4.0, a = i / 4.0 * kPi / 2;
            p.cp(i, j) = Vec3d(r * std::cos(a), r * std::sin(a), 0.0);
        }
    const Vec3d n = p.normal(0.5, 0.0);
    EXPECT_NEAR(std::abs(n.z), 1.0, 1e-9);
}

TEST(BiquarticPatch, BoundsContainTheSurface) {
    const BiquarticPatch p = test::random_patch(5);
    const Box3d b = p.bounds();
    for (int k = 0; k <= 20; ++k)
        for (int m = 0; m <= 20; ++m) EXPECT_TRUE(b.intersects(p.evaluate(k / 20.0, m / 20.0)));
}

TEST(BiquarticPatch, EdgeCurvesAreTheBorders) {
    const BiquarticPatch p = test::random_patch(9);
    for (double t : {0.0, 0.25, 0.6, 1.0}) {
        EXPECT_LT((evaluate_quartic(p.edge_curve(PatchEdge::W0), t) - p.evaluate(t, 0)).length(), 1e-13);
        EXPECT_LT((evaluate_quartic(p.edge_curve(PatchEdge::U1), t) - p.evaluate(1, t)).length(), 1e-13);
        EXPECT_LT((evaluate_quartic(p.edge_curve(PatchEdge::W1), t) - p.evaluate(t, 1)).length(), 1e-13);
        EXPECT_LT((evaluate_quartic(p.edge_curve(PatchEdge::U0), t) - p.evaluate(0, t)).length(), 1e-13);
        EXPECT_LT((evaluate_quartic(p.iso_curve_u(0.3), t) - p.evaluate(t, 0.3)).length(), 1e-13);
        EXPECT_LT((evaluate_quartic(p.iso_curve_w(0.7), t) - p.evaluate(0.7, t)).length(), 1e-13);
    }
}

}  // namespace
}  // namespace kao

namespace kao {
namespace {

TEST(BiquarticPatch, GridEvaluationMatchesPointEvaluation) {
    const BiquarticPatch p = test::random_patch(21);
    const double us[4] = {0.0, 0.2, 0.55, 1.0}, ws[3] = {0.1, 0.5, 0.93};
    Vec3d pts[12], nrm[12];
    p.evaluate_grid(us, 4, ws, 3, pts, nrm);
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 4; ++i) {
            EXPECT_LT((pts[i + 4 * j] - p.evaluate(us[i], ws[j])).length(), 1e-13);
            EXPECT_LT((nrm[i + 4 * j] - p.normal(us[i], ws[j])).length(), 1e-10);
        }
}

}  // namespace
}  // namespace kao
