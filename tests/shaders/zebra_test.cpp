// Zebra [S3.5]: the stripe depends only on the mirror direction of the view, so tilting the normal
// by a quarter band (half a stripe) of reflected angle flips it, and moving the point does not.
#include "shaders/zebra.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

ShadingPoint facing(const Vec3f& n, const Vec3f& p = Vec3f(0.0f)) {
    ShadingPoint sp;
    sp.p = p;
    sp.n = sp.ng = n.normalized();
    return sp;
}

Vec3f tilted(float rad) { return Vec3f(0, std::sin(rad), std::cos(rad)); }

TEST(Zebra, StripesFollowTheReflectedDirection) {
    const int stripes = 10;
    const ZebraShader z(Vec3f(0, 1, 0), stripes);
    const Vec3f wo(0, 0, 1);
    // Viewed head-on, a normal tilted by t about x reflects the view by 2t: a band of the half
    // turn (pi / stripes) is a normal tilt of pi / (2 stripes), half a band flips the stripe.
    const float band_tilt = float(kPi) / (2.0f * stripes);
    for (float t = 0.05f; t < 0.7f; t += 0.1f) {  // reflections in front of the surface
        const float mid = (std::floor(t / band_tilt) + 0.25f) * band_tilt;  // a quarter into a band
        const Vec3f a = z.emission(facing(tilted(mid)), wo), b = z.emission(facing(tilted(mid + 0.5f * band_tilt)), wo);
        EXPECT_NE(a, b) << t;
        EXPECT_EQ(z.emission(facing(tilted(mid), Vec3f(3, -2, 7)), wo), a);  // position plays no part
    }
}

TEST(Zebra, UnlitSoLightsDoNotMixIn) {
    const ZebraShader z;
    const ShadingPoint sp = facing(Vec3f(0, 0, 1));
    EXPECT_EQ(z.scatter(sp, Vec3f(0, 1, 0), Vec3f(0, 0, 1)), Vec3f(0.0f));
    EXPECT_EQ(z.albedo(sp), Vec3f(0.0f));
}

}  // namespace
}  // namespace kao
