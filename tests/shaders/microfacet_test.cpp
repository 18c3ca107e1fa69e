// Microfacet pieces: the lobe's sampling density is the density of the directions it draws, both
// it and the glossy-diffuse mixture integrate to at most 1 over the hemisphere, and no lobe
// reflects more than it receives (white furnace).
#include "shaders/microfacet.h"
#include <gtest/gtest.h>
#include <random>

namespace kao {
namespace {

// Integral of f over the upper hemisphere (n = +Y) by a midpoint rule in (cos theta, phi).
template <class F>
double hemisphere_integral(F f, int nt = 600, int np = 300) {
    double sum = 0;
    for (int i = 0; i < nt; ++i) {
        const double c = (i + 0.5) / nt, s = std::sqrt(1 - c * c);
        for (int j = 0; j < np; ++j) {
            const double phi = 2 * kPi * (j + 0.5) / np;
            sum += f(Vec3f(float(s * std::cos(phi)), float(c), float(s * std::sin(phi))));
        }
    }
    return sum * 2 * kPi / (double(nt) * np);
}

TEST(Microfacet, SampledDirectionsFollowTheirPdf) {
    const Vec3f n(0, 1, 0);
    const Vec3f wo = Vec3f(0.5f, 0.8f, 0.1f).normalized();
    const GlossyDiffuseSampling s{SpecularLobe{0.04f, 0.4f}, 0.5f};
    // The pdf integrates to the share of directions above the surface (at most 1).
    const double total = hemisphere_integral([&](const Vec3f& wi) { return s.pdf(n, wo, wi); });
    EXPECT_LE(total, 1.0 + 1e-3);
    EXPECT_GT(total, 0.9);
    // A histogram over cos(theta) of sampled directions matches the pdf integrated per bin.
    constexpr int kBins = 8;
    std::vector<double> counted(kBins, 0.0), expected(kBins, 0.0);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const int draws = 400000;
    for (int k = 0; k < draws; ++k) {
        Vec3f wi;
        if (s.sample(n, wo, Vec2f(u(rng), u(rng)), wi) <= 0.0f) continue;
        counted[std::min(kBins - 1, int(wi.y * kBins))] += 1.0 / draws;
    }
    for (int b = 0; b < kBins; ++b)
        expected[size_t(b)] = hemisphere_integral([&](const Vec3f& wi) {
            return int(wi.y * kBins) == b ? s.pdf(n, wo, wi) : 0.0f;
        });
    for (int b = 0; b < kBins; ++b) EXPECT_NEAR(counted[size_t(b)], expected[size_t(b)], 0.004) << "bin " << b;
}

TEST(Microfacet, LobeReflectsNoMoreThanItReceives) {
    const Vec3f n(0, 1, 0);
    for (float roughness : {0.3f, 0.6f, 0.9f}) {
        for (float view : {0.1f, 0.5f, 1.0f}) {
            const Vec3f wo = Vec3f(std::sqrt(1 - view * view), view, 0.0f);
            const SpecularLobe lobe{1.0f, roughness};  // f0 = 1: a perfect conductor's worst case
            const double albedo = hemisphere_integral([&](const Vec3f& wi) { return lobe.scatter(n, wi, wo); });
            EXPECT_LE(albedo, 1.0 + 1e-2) << roughness << " " << view;
            EXPECT_GT(albedo, 0.1) << roughness << " " << view;
        }
    }
}

}  // namespace
}  // namespace kao
