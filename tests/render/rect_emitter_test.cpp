// RectEmitter: unbiased against a brute-force integral of L cos cos' / r^2 over a fine grid of
// the rectangle (in front, at an angle, partly below the surface's horizon); dark behind.
#include "render/rect_emitter.h"
#include "support/irradiance.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>

namespace kao {
namespace {

constexpr int kSamples = 1 << 19;

// Midpoint rule over n x n cells of the parallelogram, in double.
double grid_irradiance(const Vec3d& centre, const Vec3d& eu, const Vec3d& ev, double radiance, const Vec3d& p,
                       const Vec3d& n, int cells = 1500) {
    const Vec3d normal = eu.cross(ev).normalized();
    const double cell_area = eu.cross(ev).length() / (double(cells) * cells);
    double sum = 0;
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            const Vec3d q = centre + eu * ((i + 0.5) / cells - 0.5) + ev * ((j + 0.5) / cells - 0.5);
            const Vec3d to = q - p;
            const double r2 = to.length2(), r = std::sqrt(r2);
            const double cos_p = std::max(0.0, to.dot(n) / r), cos_l = std::max(0.0, -to.dot(normal) / r);
            sum += radiance * cos_p * cos_l / r2 * cell_area;
        }
    return sum;
}

Vec3f f(const Vec3d& v) { return to_float(v); }

struct Case {
    Vec3d centre, eu, ev, p, n;
    double relative;  // the tolerance: four standard errors of 2^19 samples, rounded up
};

TEST(RectEmitter, IrradianceMatchesAFineGridIntegral) {
    const Case cases[] = {
        // Straight below a 1 x 2 soft box facing down.
        {{0, 2, 0}, {1, 0, 0}, {0, 0, 2}, {0, 0, 0}, {0, 1, 0}, 2e-3},
        // Off to the side, surface tilted toward it; a parallelogram.
        {{1, 1.5, -0.5}, {0.8, 0, 0.3}, {0.2, 0, 1.2}, {-0.4, 0.2, 0.3}, Vec3d(0.4, 1, -0.2).normalized(), 3e-3},
        // Close and large: part of it below the surface's horizon.
        {{0.3, 0.4, 0}, {2, 0, 0}, {0, 0, 2}, {0, 0, 0}, Vec3d(1, 0.3, 0).normalized(), 1.2e-2},
    };
    for (const Case& c : cases) {
        // edge_u x edge_v must point toward p: flip ev where needed.
        const Vec3d ev = c.eu.cross(c.ev).dot(c.p - c.centre) > 0 ? c.ev : -c.ev;
        const RectEmitter light(f(c.centre), f(c.eu), f(ev), Vec3f(1.5f), 1);
        const double expected = grid_irradiance(c.centre, c.eu, ev, 1.5, c.p, c.n);
        ASSERT_GT(expected, 0.05);
        EXPECT_TRUE(test::agrees(test::estimate_irradiance(light, f(c.p), f(c.n), kSamples), expected, c.relative))
            << "centre " << c.centre;
    }
}

TEST(RectEmitter, SampleWeightAndDensityAreTheAreaChangeOfVariables) {
    const RectEmitter light(Vec3f(0, 2, 0), Vec3f(1, 0, 0), Vec3f(0, 0, 2), Vec3f(1.0f), 1);
    ASSERT_NEAR(light.normal().y, -1.0f, 1e-6f);
    EXPECT_NEAR(light.area(), 2.0f, 1e-6f);
    const Vec3f p(0.3f, 0.0f, 0.1f);
    // The corner point of u = (0, 0): center - edge_u/2 - edge_v/2 = (-0.5, 2, -1).
    const LightSample s = light.sample(p, Vec3f(0, 1, 0), Vec2f(0.0f, 0.0f));
    const Vec3f q(-0.5f, 2.0f, -1.0f);
    EXPECT_NEAR((p + s.wi * s.distance - q).length(), 0.0f, 1e-5f);
    const float d2 = (q - p).length2(), cos_l = (q - p).normalized().y;  // the normal is -Y
    EXPECT_NEAR(s.pdf, d2 / (cos_l * 2.0f), 1e-4f * s.pdf);
    EXPECT_NEAR(s.weight.x, cos_l * 2.0f / d2, 1e-4f * s.weight.x);
}

TEST(RectEmitter, DensityOfADirectionIsTheSamplesDensity) {
    const RectEmitter light(Vec3f(0.2f, 2, 0), Vec3f(1, 0, 0.3f), Vec3f(0.2f, 0, 2), Vec3f(1.0f), 1);  // faces -Y
    const Vec3f p(0.3f, 0.0f, 0.1f), n(0, 1, 0);
    for (int i = 0; i < 64; ++i) {
        const LightSample s = light.sample(p, n, Vec2f((i % 8 + 0.5f) / 8, (i / 8 + 0.5f) / 8));
        EXPECT_NEAR(light.pdf(p, n, s.wi), s.pdf, 1e-4f * s.pdf);
    }
    EXPECT_EQ(light.pdf(p, n, Vec3f(0, -1, 0)), 0.0f);                // away from it
    EXPECT_EQ(light.pdf(p, n, Vec3f(0.8f, 0.6f, 0.0f)), 0.0f);        // past its edge
    EXPECT_EQ(light.pdf(Vec3f(0, 3, 0), n, Vec3f(0, -1, 0)), 0.0f);   // from behind
}

TEST(RectEmitter, DarkBehind) {
    const RectEmitter light(Vec3f(0, 2, 0), Vec3f(1, 0, 0), Vec3f(0, 0, 2), Vec3f(1.0f), 1);  // faces -Y
    for (int i = 0; i < 16; ++i) {
        const LightSample s = light.sample(Vec3f(0.1f, 3.0f, 0.0f), Vec3f(0, -1, 0), Vec2f((i % 4 + 0.5f) / 4, (i / 4 + 0.5f) / 4));
        EXPECT_EQ(s.weight, Vec3f(0.0f));
    }
}

}  // namespace
}  // namespace kao
