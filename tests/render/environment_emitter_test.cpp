// EnvironmentEmitter: the lat-long mapping and rotation as documented (Blender's convention in
// kao's +Y-up world), irradiance against analytic values (constant and two-valued images), the
// density integrating to one and matching where samples land, bright texels drawn more often.
#include "render/environment_emitter.h"
#include "support/irradiance.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

namespace kao {
namespace {

Image make_image(int w, int h, const std::function<float(int x, int y)>& value) {
    Image img;
    img.width = w;
    img.height = h;
    img.rgb.resize(size_t(3 * w * h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) img.rgb[size_t(3 * (y * w + x) + c)] = value(x, y);
    return img;
}

// A studio-like test image: a dim gradient, a bright patch and a dimmer one.
Image studio_image(int w = 64, int h = 32) {
    return make_image(w, h, [=](int x, int y) {
        float v = 0.1f + 0.2f * float(y) / float(h);
        if (x >= 10 && x < 16 && y >= 6 && y < 11) v = 40.0f;
        if (x >= 40 && x < 48 && y >= 12 && y < 18) v = 4.0f;
        return v;
    });
}

Vec3f spherical(double theta, double phi) {  // theta from +Y, phi from +X toward +Z
    return Vec3f(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)), float(std::sin(theta) * std::sin(phi)));
}

constexpr int kSamples = 1 << 20;

// The environment's density of a direction (the same from every point and normal).
float density(const EnvironmentEmitter& env, const Vec3f& d) { return env.pdf(Vec3f(0.0f), Vec3f(0, 1, 0), d); }

TEST(EnvironmentEmitter, MappingFollowsBlendersEnvironmentTexture) {
    const EnvironmentEmitter env(make_image(8, 4, [](int, int) { return 1.0f; }), 1, 0, false, 1);
    const auto st = [&](const Vec3f& d) { return env.coordinates(d); };
    EXPECT_NEAR(st(Vec3f(1, 0, 0)).x, 0.5f, 1e-6f);   // the image centre faces +X
    EXPECT_NEAR(st(Vec3f(0, 0, -1)).x, 0.25f, 1e-6f); // the left quarter faces -Z
    EXPECT_NEAR(st(Vec3f(0, 0, 1)).x, 0.75f, 1e-6f);
    EXPECT_NEAR(st(Vec3f(-1, 0, 1e-7f)).x, 1.0f, 1e-6f);
    EXPECT_NEAR(st(Vec3f(-1, 0, -1e-7f)).x, 0.0f, 1e-6f);
    EXPECT_NEAR(st(Vec3f(0, 1, 0)).y, 0.0f, 1e-6f);   // row 0 is up
    EXPECT_NEAR(st(Vec3f(0, -1, 0)).y, 1.0f, 1e-6f);
    EXPECT_NEAR(st(Vec3f(1, 1, 0).normalized()).y, 0.25f, 1e-6f);
    for (const Vec2f& p : {Vec2f(0.1f, 0.2f), Vec2f(0.6f, 0.7f), Vec2f(0.9f, 0.45f)}) {
        EXPECT_NEAR((env.coordinates(env.direction(p)) - p).length(), 0.0f, 1e-5f);
    }
}

TEST(EnvironmentEmitter, RotationTurnsTheImageAboutY) {
    // Bright only around the image centre (s = t = 1/2).
    const auto bright_centre = [](int x, int y) { return (x == 15 || x == 16) && (y == 7 || y == 8) ? 10.0f : 0.0f; };
    const EnvironmentEmitter unturned(make_image(32, 16, bright_centre), 1, 0, true, 1);
    EXPECT_NEAR(unturned.escaped(Vec3f(1, 0, 0)).x, 10.0f, 1e-4f);
    EXPECT_EQ(unturned.escaped(Vec3f(0, 0, -1)).x, 0.0f);
    const EnvironmentEmitter turned(make_image(32, 16, bright_centre), 1, float(kPi / 2), true, 1);
    EXPECT_NEAR(turned.escaped(Vec3f(0, 0, -1)).x, 10.0f, 1e-4f);  // +90°: the centre now faces -Z
    EXPECT_EQ(turned.escaped(Vec3f(1, 0, 0)).x, 0.0f);
    const EnvironmentEmitter back(make_image(32, 16, bright_centre), 1, float(-kPi / 2), true, 1);
    EXPECT_NEAR(back.escaped(Vec3f(0, 0, 1)).x, 10.0f, 1e-4f);
    // The samples come from where the light now is.
    std::mt19937 rng(5);
    Vec3f mean(0.0f);
    for (int i = 0; i < 1000; ++i) {
        const float ux = test::uniform01(rng), uy = test::uniform01(rng);
        mean += turned.sample(Vec3f(0.0f), Vec3f(0, 1, 0), Vec2f(ux, uy)).wi / 1000.0f;
    }
    EXPECT_LT((mean.normalized() - Vec3f(0, 0, -1)).length(), 0.02f);
}

TEST(EnvironmentEmitter, EscapingRaysSeeItAndItsDensityIgnoresThePoint) {
    const EnvironmentEmitter env(studio_image(), 1, 0.2f, false, 1);
    EXPECT_TRUE(env.seen_by_escaping_rays());
    const Vec3f d = Vec3f(-0.4f, 0.5f, 0.3f).normalized();
    EXPECT_EQ(env.pdf(Vec3f(3, 1, 2), Vec3f(1, 0, 0), d), density(env, d));
    EXPECT_GT(density(env, d), 0.0f);
}

TEST(EnvironmentEmitter, IntensityScalesTheImage) {
    const EnvironmentEmitter env(make_image(8, 4, [](int, int) { return 0.5f; }), 3, 0, false, 1);
    EXPECT_NEAR(env.escaped(Vec3f(0.3f, 0.4f, 0.5f)).y, 1.5f, 1e-6f);
}

TEST(EnvironmentEmitter, ConstantImageGivesPiL) {
    const EnvironmentEmitter env(make_image(32, 16, [](int, int) { return 0.7f; }), 2, 0.3f, false, 1);
    for (const Vec3f& n : {Vec3f(0, 1, 0), Vec3f(0, 0, -1), Vec3f(0.3f, -0.8f, 0.52f).normalized()}) {
        EXPECT_TRUE(test::agrees(test::estimate_irradiance(env, Vec3f(0.0f), n, kSamples), kPi * 1.4, 6e-3)) << n;
    }
}

TEST(EnvironmentEmitter, TwoValuedImageGivesItsAnalyticIrradiance) {
    // Left half (s < 1/2: the hemisphere z < 0) A, right half B; the bilinear lookup ramps
    // between them over half a texel either side of both seams.
    const int w = 64, h = 32;
    const double a = 4.0, b = 1.0;
    const EnvironmentEmitter env(make_image(w, h, [=](int x, int) { return x < w / 2 ? float(a) : float(b); }), 1, 0,
                                 false, 1);
    // Facing up: each row's ramp integrates to the box's value, so E = pi (A + B) / 2.
    EXPECT_TRUE(test::agrees(test::estimate_irradiance(env, Vec3f(0.0f), Vec3f(0, 1, 0), kSamples), kPi * (a + b) / 2,
                             6e-3));
    // Facing -Z: E = (pi/2) * integral of L(phi) max(0, -sin phi) dphi = pi A plus, at each of the
    // two seams, (pi/2)(B - A) * integral over [0, D/2] of (1/2 - x/D) sin x dx (D: a texel's
    // width in phi).
    const double d = 2 * kPi / w, half = d / 2;
    const double ramp = 0.5 * (1 - std::cos(half)) - (std::sin(half) - half * std::cos(half)) / d;
    const double expected = kPi * a + kPi * (b - a) * ramp;
    EXPECT_TRUE(test::agrees(test::estimate_irradiance(env, Vec3f(0.0f), Vec3f(0, 0, -1), kSamples), expected, 4e-3));
    // Facing +Z, the dark half (sampled less: noisier).
    EXPECT_TRUE(test::agrees(test::estimate_irradiance(env, Vec3f(0.0f), Vec3f(0, 0, 1), kSamples),
                             kPi * b + kPi * (a - b) * ramp, 1.2e-2));
}

TEST(EnvironmentEmitter, LightBlendedIntoBlackTexelsIsSampledToo) {
    // One bright texel on black: the bilinear lookup spreads it over its neighbours, which must
    // have density too. Reference: a fine quadrature of the lookup over the hemisphere.
    const EnvironmentEmitter env(make_image(16, 8, [](int x, int y) { return x == 5 && y == 2 ? 100.0f : 0.0f; }), 1,
                                 0, false, 1);
    const Vec3f n = env.direction(Vec2f(5.5f / 16, 2.5f / 8));
    const int nt = 1024, np = 2048;
    double expected = 0;
    for (int i = 0; i < nt; ++i) {
        const double theta = kPi * (i + 0.5) / nt;
        for (int j = 0; j < np; ++j) {
            const Vec3f d = spherical(theta, 2 * kPi * (j + 0.5) / np);
            expected += env.escaped(d).x * std::max(0.0f, d.dot(n)) * std::sin(theta) * (kPi / nt) * (2 * kPi / np);
        }
    }
    EXPECT_TRUE(test::agrees(test::estimate_irradiance(env, Vec3f(0.0f), n, kSamples), expected, 1e-2));
}

// A rotation of a whole number of texels (of the 64 x 32 studio image): the density is then
// constant over each cell of a quadrature grid aligned with the texels, and the midpoint rule is
// exact.
const float kTexelRotation = float(2 * kPi * 5 / 64);

// Probability of a (theta, phi) box under env.pdf, by the midpoint rule (phi from +X toward +Z).
double box_probability(const EnvironmentEmitter& env, double t0, double t1, double p0, double p1, int n) {
    double sum = 0;
    for (int i = 0; i < n; ++i) {
        const double theta = t0 + (t1 - t0) * (i + 0.5) / n;
        for (int j = 0; j < n; ++j) {
            const double phi = p0 + (p1 - p0) * (j + 0.5) / n;
            sum += density(env, spherical(theta, phi)) * std::sin(theta);
        }
    }
    return sum * (t1 - t0) * (p1 - p0) / (double(n) * n);
}

TEST(EnvironmentEmitter, DensityIntegratesToOneOverTheSphere) {
    const EnvironmentEmitter env(studio_image(), 1, kTexelRotation, false, 1);
    EXPECT_NEAR(box_probability(env, 0, kPi, 0, 2 * kPi, 1024), 1.0, 1e-4);
    // Unaligned, a rotation still keeps the total.
    const EnvironmentEmitter turned(studio_image(), 1, 0.4f, false, 1);
    EXPECT_NEAR(box_probability(turned, 0, kPi, 0, 2 * kPi, 1024), 1.0, 2e-3);
}

TEST(EnvironmentEmitter, SamplesLandWhereTheDensitySays) {
    const EnvironmentEmitter env(studio_image(), 1, kTexelRotation, false, 1);
    const int bt = 8, bp = 16, n = kSamples;  // bins of 4 x 4 texels
    std::vector<int> counts(size_t(bt * bp), 0);
    std::mt19937 rng(17);
    for (int i = 0; i < n; ++i) {
        const float ux = test::uniform01(rng), uy = test::uniform01(rng);
        const LightSample s = env.sample(Vec3f(0.0f), Vec3f(0, 1, 0), Vec2f(ux, uy));
        ASSERT_GT(s.pdf, 0.0f);
        ASSERT_NEAR(s.wi.length(), 1.0f, 1e-5f);
        double phi = std::atan2(double(s.wi.z), double(s.wi.x));
        if (phi < 0) phi += 2 * kPi;
        const int it = std::min(bt - 1, int(std::acos(std::clamp(double(s.wi.y), -1.0, 1.0)) / kPi * bt));
        const int ip = std::min(bp - 1, int(phi / (2 * kPi) * bp));
        ++counts[size_t(it * bp + ip)];
    }
    for (int it = 0; it < bt; ++it)
        for (int ip = 0; ip < bp; ++ip) {
            const double expected =
                n * box_probability(env, kPi * it / bt, kPi * (it + 1) / bt, 2 * kPi * ip / bp, 2 * kPi * (ip + 1) / bp, 16);
            EXPECT_NEAR(counts[size_t(it * bp + ip)], expected, 5 * std::sqrt(expected) + 2)
                << "bin theta " << it << " phi " << ip;
        }
}

TEST(EnvironmentEmitter, SampleDensityIsTheDensityOfItsDirection) {
    const EnvironmentEmitter env(studio_image(), 1, 0.7f, false, 1);
    std::mt19937 rng(19);
    int mismatches = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        const float ux = test::uniform01(rng), uy = test::uniform01(rng);
        const LightSample s = env.sample(Vec3f(0.0f), Vec3f(0, 1, 0), Vec2f(ux, uy));
        mismatches += std::abs(s.pdf - density(env, s.wi)) > 1e-3f * s.pdf;  // only on texel edges, by rounding
        EXPECT_NEAR(s.weight.x, env.escaped(s.wi).x / s.pdf, 2e-3f * s.weight.x + 1e-6f);
    }
    EXPECT_LT(mismatches, n / 1000);
}

TEST(EnvironmentEmitter, BrightTexelsAreSampledProportionallyMoreOften) {
    // One texel value 1 everywhere but a 6 x 6 block of 50 on the same rows as a dark block.
    const int w = 64, h = 32;
    const EnvironmentEmitter env(
        make_image(w, h, [](int x, int y) { return x >= 20 && x < 26 && y >= 13 && y < 19 ? 50.0f : 1.0f; }), 1, 0,
        false, 1);
    // Inside the block's inner 4 x 4 and a 4 x 4 on the same rows far from it (their 3 x 3
    // neighbourhoods lie wholly in the bright, or the dark, part).
    const auto inside = [](const Vec2f& st, int x0) {
        const int x = int(st.x * 64), y = int(st.y * 32);
        return x >= x0 && x < x0 + 4 && y >= 14 && y < 18;
    };
    EXPECT_NEAR(density(env, env.direction(Vec2f(22.5f / w, 15.5f / h))) / density(env, env.direction(Vec2f(42.5f / w, 15.5f / h))),
                50.0f, 1e-3f);
    std::mt19937 rng(23);
    int bright = 0, dark = 0;
    for (int i = 0; i < kSamples; ++i) {
        const float ux = test::uniform01(rng), uy = test::uniform01(rng);
        const Vec2f st = env.coordinates(env.sample(Vec3f(0.0f), Vec3f(0, 1, 0), Vec2f(ux, uy)).wi);
        bright += inside(st, 21);
        dark += inside(st, 41);
    }
    ASSERT_GT(dark, 1000);
    EXPECT_NEAR(double(bright) / dark, 50.0, 50.0 * 5 / std::sqrt(double(dark)));
}

}  // namespace
}  // namespace kao
