// SphereEmitter: unbiased against the analytic irradiance of a uniform sphere, pi L sin^2(alpha)
// cos(beta) while the whole sphere is above the horizon; the sampled distance reaches the
// sphere's near side; no light from inside.
#include "render/sphere_emitter.h"
#include "support/irradiance.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

constexpr int kSamples = 1 << 18;

double sphere_irradiance(double radiance, double radius, double distance, double tilt_rad) {
    const double sin_a = radius / distance;
    return kPi * radiance * sin_a * sin_a * std::cos(tilt_rad);
}

TEST(SphereEmitter, IrradianceFacingTheSphereIsPiLSinSquaredAlpha) {
    const Vec3f centre(1.0f, 2.0f, -3.0f);
    for (float distance : {1.1f, 2.0f, 10.0f, 100.0f}) {
        const SphereEmitter light(centre, 0.5f, Vec3f(3.0f), 1);
        const Vec3f p = centre + Vec3f(0.6f, 0.0f, 0.8f) * distance;
        const Vec3f n = (centre - p).normalized();
        EXPECT_TRUE(test::agrees(test::estimate_irradiance(light, p, n, kSamples), sphere_irradiance(3, 0.5, distance, 0),
                                 2e-3))
            << "distance " << distance;
    }
}

TEST(SphereEmitter, IrradianceFallsWithTheCosineOfATiltedNormal) {
    const SphereEmitter light(Vec3f(0.0f), 1.0f, Vec3f(2.0f), 1);
    const Vec3f p(0.0f, 0.0f, 4.0f);
    const float tilt = 0.9f;  // the cone's half angle is asin(1/4) = 0.25: fully above the horizon
    const Vec3f n(std::sin(tilt), 0.0f, -std::cos(tilt));
    EXPECT_TRUE(test::agrees(test::estimate_irradiance(light, p, n, kSamples), sphere_irradiance(2, 1, 4, tilt), 3e-3));
}

TEST(SphereEmitter, SampledDistanceReachesTheNearSide) {
    const Vec3f centre(0.0f, 1.0f, 0.0f);
    const SphereEmitter light(centre, 0.3f, Vec3f(1.0f), 1);
    const Vec3f p(0.5f, 0.2f, 1.5f);
    for (int i = 0; i < 64; ++i) {
        const LightSample s = light.sample(p, Vec3f(0, 1, 0), Vec2f((i % 8 + 0.5f) / 8, (i / 8 + 0.5f) / 8));
        const Vec3f q = p + s.wi * s.distance;
        EXPECT_NEAR((q - centre).length(), 0.3f, 1e-4f);
        EXPECT_LE((q - p).dot(q - centre), 1e-5f) << "the far side faces away from p";
        EXPECT_NEAR(s.pdf, light.pdf(p, Vec3f(0, 1, 0), s.wi), 1e-3f * s.pdf);
    }
}

TEST(SphereEmitter, NoLightFromInside) {
    const SphereEmitter light(Vec3f(0.0f), 1.0f, Vec3f(1.0f), 1);
    const LightSample s = light.sample(Vec3f(0.2f, 0.1f, 0.0f), Vec3f(0, 1, 0), Vec2f(0.3f, 0.6f));
    EXPECT_EQ(s.weight, Vec3f(0.0f));
    EXPECT_EQ(light.pdf(Vec3f(0.2f, 0.1f, 0.0f), Vec3f(0, 1, 0), Vec3f(0, 1, 0)), 0.0f);
}

TEST(SphereEmitter, ADistantSmallSphereKeepsItsSolidAngle) {
    // sin(alpha) = 1e-4: 1 - cos(alpha) = 5e-9 is below float's resolution near 1.
    const SphereEmitter light(Vec3f(0.0f), 0.01f, Vec3f(1.0f), 1);
    const LightSample s = light.sample(Vec3f(0.0f, 0.0f, 100.0f), Vec3f(0, 0, -1), Vec2f(0.5f, 0.5f));
    EXPECT_NEAR(s.weight.x, kPi * 1e-8, 1e-3 * kPi * 1e-8);
}

}  // namespace
}  // namespace kao
