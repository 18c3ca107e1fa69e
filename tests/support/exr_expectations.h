// Test support: checks of an EXR frame's header in one call each: its data and display windows as
// OpenImageIO reads them (overscan frames carry a data window larger than the display window), and
// its SMPTE timeCode as OpenEXR reads it (issue 5); and every channel of a frame as floats, for
// bit-for-bit comparisons (issue 6).
#pragma once
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfTimeCode.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <string>
#include <vector>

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

// The header must carry the timeCode hh:mm:ss:ff, drop-frame or not.
inline void expect_timecode(const Imf::Header& header, int hours, int minutes, int seconds, int frame,
                            bool drop_frame) {
    ASSERT_TRUE(Imf::hasTimeCode(header));
    const Imf::TimeCode tc = Imf::timeCode(header);
    EXPECT_EQ(tc.hours(), hours);
    EXPECT_EQ(tc.minutes(), minutes);
    EXPECT_EQ(tc.seconds(), seconds);
    EXPECT_EQ(tc.frame(), frame);
    EXPECT_EQ(tc.dropFrame(), drop_frame);
}

// Every channel of every pixel of the image at `path`, as floats (empty, with a failure, if it
// does not open).
inline std::vector<float> exr_pixels(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in) << path;
    if (!in) return {};
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<float> px(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
    EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()));
    return px;
}

}  // namespace kao::test
