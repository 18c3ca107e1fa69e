// IrradianceSH against closed forms: radiance of bands 0-2 (constant, linear, quadratic in the
// direction) convolves exactly, E_lm = A_l L_lm; and against the environment emitter's own
// Monte Carlo irradiance on a studio-like image, where bands 0-2 are an approximation.
#include "render/irradiance_sh.h"
#include "render/environment_emitter.h"
#include "support/irradiance.h"
#include <gtest/gtest.h>
#include <cmath>
#include <functional>

namespace kao {
namespace {

// A light whose escaped radiance is a given function of the direction (grey).
class FunctionLight : public Emitter {
public:
    explicit FunctionLight(std::function<float(const Vec3f&)> f) : f_(std::move(f)) {}
    LightSample sample(const Vec3f&, const Vec3f&, const Vec2f&) const override { return {}; }
    Vec3f escaped(const Vec3f& d) const override { return Vec3f(f_(d)); }
    bool seen_by_escaping_rays() const override { return true; }

private:
    std::function<float(const Vec3f&)> f_;
};

const Vec3f kNormals[] = {Vec3f(0, 1, 0), Vec3f(0, -1, 0), Vec3f(1, 0, 0), Vec3f(0, 0, -1),
                          Vec3f(0.3f, -0.5f, 0.81f).normalized(), Vec3f(-0.7f, 0.2f, -0.4f).normalized()};

TEST(IrradianceSH, ConstantRadianceGivesPiTimesIt) {
    const IrradianceSH e = IrradianceSH::of(FunctionLight([](const Vec3f&) { return 0.7f; }));
    for (const Vec3f& n : kNormals) EXPECT_NEAR(e.at(n).x, kPi * 0.7, 1e-3) << n;
}

TEST(IrradianceSH, LinearRadianceConvolvesExactly) {
    // L = a + b.d: E(n) = pi a + (2 pi / 3) b.n, on all three axes (a wrong basis index shows).
    const Vec3f b(0.2f, 0.3f, -0.1f);
    const IrradianceSH e = IrradianceSH::of(FunctionLight([&](const Vec3f& d) { return 1.0f + b.dot(d); }));
    for (const Vec3f& n : kNormals) EXPECT_NEAR(e.at(n).x, kPi + 2.0 * kPi / 3.0 * b.dot(n), 2e-3) << n;
}

TEST(IrradianceSH, QuadraticRadianceConvolvesExactly) {
    // L = (d.u)^2 = 1/3 + ((d.u)^2 - 1/3): E(n) = pi / 3 + (pi / 4) ((n.u)^2 - 1/3).
    const Vec3f u = Vec3f(0.5f, -0.2f, 0.7f).normalized();
    const IrradianceSH e = IrradianceSH::of(FunctionLight([&](const Vec3f& d) { return d.dot(u) * d.dot(u); }));
    for (const Vec3f& n : kNormals) {
        const double c = n.dot(u);
        EXPECT_NEAR(e.at(n).x, kPi / 3.0 + kPi / 4.0 * (c * c - 1.0 / 3.0), 2e-3) << n;
    }
}

TEST(IrradianceSH, ClosesOnAnEnvironmentsSampledIrradiance) {
    // A bright window above one side and a dim floor: E(n) from the emitter's own importance
    // samples, against the nine coefficients; bands 0-2 lose the window's sharp edge only.
    Image img;
    img.width = 64;
    img.height = 32;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const float v = (y < 10 && x > 20 && x < 36) ? 4.0f : (y > 20 ? 0.1f : 0.4f);
            img.rgb.insert(img.rgb.end(), {v, v, v});
        }
    const EnvironmentEmitter env(img, 1.0f, 0.3f, false, 1);
    const IrradianceSH e = IrradianceSH::of(env);
    for (const Vec3f& n : kNormals) {
        const test::Estimate mc = test::estimate_irradiance(env, Vec3f(0.0f), n, 200000);
        EXPECT_NEAR(e.at(n).x, mc.mean, 0.08 * mc.mean + 4 * mc.std_error) << n;
    }
}

}  // namespace
}  // namespace kao
