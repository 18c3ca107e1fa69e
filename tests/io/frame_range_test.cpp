// Tests for parse_frame_range: the accepted forms, order and duplicates, and every rejection.
#include "io/frame_range.h"
#include "base/error.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

using Frames = std::vector<int>;

TEST(FrameRange, SingleFrame) { EXPECT_EQ(parse_frame_range("12", "--frames"), Frames{12}); }

TEST(FrameRange, InclusiveRange) {
    EXPECT_EQ(parse_frame_range("1-5", "--frames"), (Frames{1, 2, 3, 4, 5}));
    EXPECT_EQ(parse_frame_range("7-7", "--frames"), Frames{7});
}

TEST(FrameRange, RangeWithStepStopsAtOrBeforeTheEnd) {
    EXPECT_EQ(parse_frame_range("1-100x25", "--frames"), (Frames{1, 26, 51, 76}));
    EXPECT_EQ(parse_frame_range("1-101x25", "--frames"), (Frames{1, 26, 51, 76, 101}));
}

TEST(FrameRange, ListKeepsOrderGiven) {
    EXPECT_EQ(parse_frame_range("9-12,1,5", "--frames"), (Frames{9, 10, 11, 12, 1, 5}));
}

TEST(FrameRange, DuplicatesKeepTheirFirstOccurrence) {
    EXPECT_EQ(parse_frame_range("5,1-6x2,5,3", "--frames"), (Frames{5, 1, 3}));
}

TEST(FrameRange, SpacesAroundItemsAreAllowed) {
    EXPECT_EQ(parse_frame_range(" 1 , 3-4 ", "--frames"), (Frames{1, 3, 4}));
}

TEST(FrameRange, NegativeFrames) {
    EXPECT_EQ(parse_frame_range("-5--3", "--frames"), (Frames{-5, -4, -3}));
    EXPECT_EQ(parse_frame_range("-2-1", "--frames"), (Frames{-2, -1, 0, 1}));
    EXPECT_EQ(parse_frame_range("-7", "--frames"), Frames{-7});
}

TEST(FrameRange, BadTextNamesTheSourceAndTheExpectedForm) {
    try {
        parse_frame_range("1-", "--frames");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "--frames");
        EXPECT_STREQ(e.what(),
                     "--frames: expected a frame range like 1-100, 1-100x5 or 1,5,9-12, got \"1-\"");
    }
}

TEST(FrameRange, RejectsEveryMalformedForm) {
    for (const char* bad :
         {"",       " ",       ",",     "1,",  ",1",    "1,,2", "abc",      "1-abc", "1x5",         "10-1",
          "1-10x0", "1-10x-2", "1-10x", "1--", "1-2-3", "1.5",  "1-10x2x2", "+3",    "99999999999", "1 2"}) {
        EXPECT_THROW(parse_frame_range(bad, "--frames"), InputError) << '"' << bad << '"';
    }
}

TEST(FrameRange, RejectsHugeRanges) {
    EXPECT_THROW(parse_frame_range("1-2000000000", "--frames"), InputError);
    EXPECT_EQ(parse_frame_range("1-2000000000x1000000000", "--frames"), (Frames{1, 1000000001}));
}

}  // namespace
}  // namespace kao
