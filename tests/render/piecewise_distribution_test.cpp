// Piecewise-constant distributions: cells are drawn in proportion to their weights, zero-weight
// cells never, and the density a sample reports is the density at the point returned.
#include "render/piecewise_distribution.h"
#include "support/irradiance.h"
#include <gtest/gtest.h>
#include <cmath>
#include <random>

namespace kao {
namespace {

TEST(Distribution1D, CellsAreDrawnInProportionToTheirWeights) {
    const std::vector<double> w = {1, 0, 3, 0, 0, 4};
    const Distribution1D d(w);
    std::mt19937 rng(3);
    std::vector<int> counts(w.size(), 0);
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const Distribution1D::Sample s = d.sample(test::uniform01(rng));
        ASSERT_GE(s.x, 0.0f);
        ASSERT_LT(s.x, 1.0f);
        ASSERT_EQ(s.cell, int(s.x * 6)) << s.x;
        ASSERT_FLOAT_EQ(s.pdf, d.pdf(s.x));
        ++counts[size_t(s.cell)];
    }
    for (size_t c = 0; c < w.size(); ++c) {
        const double expected = n * w[c] / 8.0;
        EXPECT_NEAR(counts[c], expected, 5 * std::sqrt(expected) + 1e-9) << "cell " << c;
    }
    EXPECT_FLOAT_EQ(d.pdf(0.05f), 6.0f / 8.0f);  // weight 1 of mean 8/6
    EXPECT_FLOAT_EQ(d.pdf(0.25f), 0.0f);
}

TEST(Distribution1D, InverseCdfIsMonotoneAndLinearInsideACell) {
    const Distribution1D d({2, 1, 1});
    float last = -1;
    for (int i = 0; i < 1000; ++i) {
        const float x = d.sample(float(i) / 1000.0f).x;
        EXPECT_GT(x, last);
        last = x;
    }
    EXPECT_NEAR(d.sample(0.25f).x, 1.0f / 6.0f, 1e-6);  // half of cell 0, which holds half the mass
    EXPECT_NEAR(d.sample(0.625f).x, 1.0f / 3.0f + 1.0f / 6.0f, 1e-6);
}

TEST(Distribution1D, AllZeroWeightsGiveTheUniformDensity) {
    const Distribution1D d({0, 0, 0, 0});
    EXPECT_FLOAT_EQ(d.pdf(0.7f), 1.0f);
    EXPECT_NEAR(d.sample(0.3f).x, 0.3f, 1e-6);
}

TEST(Distribution2D, SamplesFollowTheWeightsAndReportTheirDensity) {
    const int w = 4, h = 3;
    const std::vector<double> weights = {1, 2, 0, 1,  //
                                         0, 0, 0, 0,  //
                                         5, 1, 1, 1};
    const Distribution2D d(weights, w, h);
    std::mt19937 rng(11);
    std::vector<int> counts(weights.size(), 0);
    const int n = 240000;
    for (int i = 0; i < n; ++i) {
        const float ux = test::uniform01(rng), uy = test::uniform01(rng);
        const Distribution2D::Sample s = d.sample(Vec2f(ux, uy));
        ASSERT_FLOAT_EQ(s.pdf, d.pdf(s.p));
        ++counts[size_t(int(s.p.y * h)) * size_t(w) + size_t(int(s.p.x * w))];
    }
    double integral = 0;
    for (size_t c = 0; c < weights.size(); ++c) {
        const double expected = n * weights[c] / 12.0;
        EXPECT_NEAR(counts[c], expected, 5 * std::sqrt(expected) + 1e-9) << "cell " << c;
        const Vec2f centre((float(c % w) + 0.5f) / w, (float(c / w) + 0.5f) / h);
        integral += d.pdf(centre) / (w * h);
    }
    EXPECT_NEAR(integral, 1.0, 1e-6);
}

}  // namespace
}  // namespace kao
