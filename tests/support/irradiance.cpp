// Irradiance estimate: the integrator's estimator without the shadow rays.
#include "support/irradiance.h"
#include <algorithm>
#include <cmath>

namespace kao::test {

float uniform01(std::mt19937& rng) { return float(rng() >> 8) * 0x1p-24f; }

Estimate estimate_irradiance(const Emitter& e, const Vec3f& p, const Vec3f& n, int count, uint32_t seed) {
    std::mt19937 rng(seed);
    double sum = 0, sum2 = 0;
    for (int i = 0; i < count; ++i) {
        const float ux = uniform01(rng), uy = uniform01(rng);
        const Vec2f u(ux, uy);
        const LightSample s = e.sample(p, n, u);
        const double c = s.wi.dot(n);
        const double v = c > 0 ? double(s.weight.x) * c : 0.0;
        sum += v;
        sum2 += v * v;
    }
    Estimate r;
    r.mean = sum / count;
    r.std_error = std::sqrt(std::max(0.0, sum2 / count - r.mean * r.mean) / (count - 1.0));
    return r;
}

::testing::AssertionResult agrees(const Estimate& e, double expected, double relative) {
    const double band = 4 * e.std_error + 1e-6 * std::abs(expected);  // and float rounding
    if (band > relative * std::abs(expected))
        return ::testing::AssertionFailure() << "estimate " << e.mean << " too noisy: 4 sigma = " << band << " > "
                                             << relative << " of " << expected;
    if (std::abs(e.mean - expected) > band)
        return ::testing::AssertionFailure() << "estimate " << e.mean << " +- " << e.std_error << " vs expected "
                                             << expected << " (off by " << (e.mean - expected) / e.std_error << " sigma)";
    return ::testing::AssertionSuccess() << e.mean << " +- " << e.std_error << " vs " << expected;
}

}  // namespace kao::test
