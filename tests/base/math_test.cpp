// Tests for the angle conversions beside kPi: known values, round trips, the one order of operations.
#include "base/math.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

TEST(AngleConversion, KnownValues) {
    EXPECT_EQ(radians(0.0), 0.0);
    EXPECT_EQ(radians(180.0), kPi);
    EXPECT_EQ(radians(-180.0), -kPi);
    EXPECT_DOUBLE_EQ(radians(90.0), kPi / 2);
    EXPECT_DOUBLE_EQ(radians(360.0), 2 * kPi);
    EXPECT_DOUBLE_EQ(radians(45.0), kPi / 4);
    EXPECT_EQ(degrees(0.0), 0.0);
    EXPECT_EQ(degrees(kPi), 180.0);
    EXPECT_DOUBLE_EQ(degrees(kPi / 2), 90.0);
    EXPECT_DOUBLE_EQ(degrees(-kPi / 3), -60.0);
    static_assert(radians(180.0) == kPi, "usable in constant expressions");
}

TEST(AngleConversion, RoundTrips) {
    for (double deg = -720.0; deg <= 720.0; deg += 7.25) {
        EXPECT_NEAR(degrees(radians(deg)), deg, 1e-12) << deg;
        EXPECT_NEAR(radians(degrees(radians(deg))), radians(deg), 1e-14) << deg;
    }
}

// The bits every call site had before: deg * kPi / 180, the product rounded first.
TEST(AngleConversion, SameBitsAsTheProductOverOneEighty) {
    for (double deg = -400.0; deg <= 400.0; deg += 0.37) {
        const double product = deg * kPi;
        EXPECT_EQ(radians(deg), product / 180) << deg;
        const double back = deg * 180;
        EXPECT_EQ(degrees(deg), back / kPi) << deg;
    }
}

}  // namespace
}  // namespace kao
