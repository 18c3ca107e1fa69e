// QuarticSpline [S3]: partition of unity, C2 Bezier chains, exact extraction and refinement, and
// refinement weights that are exact zeros away from a control point (bit-for-bit locality).
#include "surface/quartic_spline.h"
#include <gtest/gtest.h>
#include <cmath>
#include <random>

namespace kao {
namespace {

double eval(const QuarticSpline& s, const std::vector<double>& p, double t) {
    const int k = s.span_of(t);
    double b[5];
    s.basis(t, k, b);
    double v = 0;
    for (int a = 0; a < 5; ++a) v += b[a] * p[size_t(s.active(k, a))];
    return v;
}

std::vector<double> bezier(const QuarticSpline& s, const std::vector<double>& p, int k) {
    std::vector<double> out(5, 0.0);
    for (int r = 0; r < 5; ++r)
        for (int a = 0; a < 5; ++a) out[size_t(r)] += s.extraction(k)[size_t(5 * r + a)] * p[size_t(s.active(k, a))];
    return out;
}

double eval_bezier(const std::vector<double>& b, double s) {
    const double c[5] = {1, 4, 6, 4, 1};
    double v = 0;
    for (int r = 0; r < 5; ++r) v += c[r] * std::pow(s, r) * std::pow(1 - s, 4 - r) * b[size_t(r)];
    return v;
}

const std::vector<double> kBreaks = {0.0, 0.7, 1.0, 2.2, 2.5, 4.0};

std::vector<double> random_controls(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-1, 1);
    std::vector<double> p(static_cast<size_t>(n));
    for (double& x : p) x = d(rng);
    return p;
}

TEST(QuarticSpline, CountsAndPartitionOfUnity) {
    for (bool periodic : {false, true}) {
        const QuarticSpline s(kBreaks, periodic);
        EXPECT_EQ(s.control_count(), periodic ? 10 : 13);
        for (double t = 0.0; t <= 4.0; t += 0.0371) {
            double b[5];
            s.basis(t, s.span_of(t), b);
            double sum = 0;
            for (double x : b) {
                EXPECT_GE(x, -1e-15);
                sum += x;
            }
            EXPECT_NEAR(sum, 1.0, 1e-14) << t;
        }
    }
}

TEST(QuarticSpline, ExtractionGivesC2BezierChainsThatEvaluateTheSpline) {
    for (bool periodic : {false, true}) {
        const QuarticSpline s(kBreaks, periodic);
        const std::vector<double> p = random_controls(s.control_count(), 9);
        for (int k = 0; k < s.spans(); ++k) {
            const std::vector<double> b = bezier(s, p, k);
            const double t0 = kBreaks[size_t(k)], h = kBreaks[size_t(k + 1)] - t0;
            for (double u : {0.0, 0.3, 0.5, 0.9, 1.0}) EXPECT_NEAR(eval_bezier(b, u), eval(s, p, t0 + h * u), 1e-13);
            const int next = k + 1 < s.spans() ? k + 1 : (periodic ? 0 : -1);
            if (next < 0) continue;
            const std::vector<double> c = bezier(s, p, next);
            const double h2 = kBreaks[size_t(next + 1)] - kBreaks[size_t(next)];
            EXPECT_NEAR(b[4], c[0], 1e-14);                                            // C0
            EXPECT_NEAR((b[4] - b[3]) / h, (c[1] - c[0]) / h2, 1e-12);                 // C1
            EXPECT_NEAR((b[4] - 2 * b[3] + b[2]) / (h * h), (c[2] - 2 * c[1] + c[0]) / (h2 * h2), 1e-11);  // C2
        }
    }
}

TEST(QuarticSpline, RefinementReproducesTheSplineAndIsLocal) {
    for (bool periodic : {false, true}) {
        const QuarticSpline coarse(kBreaks, periodic);
        const QuarticSpline fine({0.0, 0.35, 0.7, 1.0, 1.6, 2.2, 2.5, 3.1, 4.0}, periodic);
        const auto rows = coarse.refinement(fine);
        ASSERT_EQ(int(rows.size()), fine.control_count());
        const std::vector<double> p = random_controls(coarse.control_count(), 4);
        std::vector<double> q(rows.size(), 0.0);
        for (size_t j = 0; j < rows.size(); ++j) {
            EXPECT_LE(rows[j].index.size(), 5u) << "fine point " << j << " depends on too many";
            for (size_t k = 0; k < rows[j].index.size(); ++k) q[j] += rows[j].weight[k] * p[size_t(rows[j].index[k])];
        }
        for (double t = 0.0; t < 4.0; t += 0.05) EXPECT_NEAR(eval(fine, q, t), eval(coarse, p, t), 1e-12) << t;
    }
}

}  // namespace
}  // namespace kao
