// Test support: an EXR's data and display windows as OpenImageIO reads them, checked in one call
// (overscan frames carry a data window larger than the display window, issue 5).
#pragma once
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

namespace kao::test {

struct Window {
    int x, y, width, height;
};

// The data window must be `data` and the display window (0, 0, display.width, display.height).
inline void expect_windows(const OIIO::ImageSpec& spec, Window data, Window display) {
    EXPECT_EQ(spec.x, data.x);
    EXPECT_EQ(spec.y, data.y);
    EXPECT_EQ(spec.width, data.width);
    EXPECT_EQ(spec.height, data.height);
    EXPECT_EQ(spec.full_x, display.x);
    EXPECT_EQ(spec.full_y, display.y);
    EXPECT_EQ(spec.full_width, display.width);
    EXPECT_EQ(spec.full_height, display.height);
}

}  // namespace kao::test
