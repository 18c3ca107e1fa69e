// Timecode: non-drop counts plainly; drop-frame at 29.97 skips ;00 and ;01 at each minute but
// every tenth, so 17982 frames after 00:00:00;00 is exactly 00:10:00;00; parsing rejects what
// cannot be a timecode at the rate.
#include "scene/timecode.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

const FrameRate k2997{30000, 1001}, k5994{60000, 1001}, k25{25, 1};

TEST(Timecode, NonDropCountsPlainly) {
    Timecode start;
    ASSERT_TRUE(parse_timecode("01:00:00:00", k25, start));
    EXPECT_EQ(timecode_after(start, 25 * 3600 - 1, k25).text(), "01:59:59:24");
    EXPECT_EQ(timecode_after(start, 25 * 3600, k25).text(), "02:00:00:00");
}

TEST(Timecode, DropFrameKeepsToTheClock) {
    Timecode start;
    ASSERT_TRUE(parse_timecode("00:00:00;00", k2997, start));
    EXPECT_EQ(timecode_after(start, 17982, k2997).text(), "00:10:00;00");
    EXPECT_EQ(timecode_after(start, 1799, k2997).text(), "00:00:59;29");
    EXPECT_EQ(timecode_after(start, 1800, k2997).text(), "00:01:00;02");  // ;00 and ;01 skipped
    EXPECT_EQ(timecode_after(start, 17981, k2997).text(), "00:09:59;29");
    // An hour of 29.97 is 107892 frames.
    EXPECT_EQ(timecode_after(start, 107892, k2997).text(), "01:00:00;00");
    // From a non-zero start: the same count.
    Timecode mid;
    ASSERT_TRUE(parse_timecode("00:01:00;02", k2997, mid));
    EXPECT_EQ(timecode_after(mid, 17982 - 1800, k2997).text(), "00:10:00;00");
    // 59.94 skips four.
    Timecode s59;
    ASSERT_TRUE(parse_timecode("00:00:00;00", k5994, s59));
    EXPECT_EQ(timecode_after(s59, 3600, k5994).text(), "00:01:00;04");
    EXPECT_EQ(timecode_after(s59, 35964, k5994).text(), "00:10:00;00");
}

TEST(Timecode, ParsingRejectsWhatIsNotATimecodeAtTheRate) {
    Timecode t;
    EXPECT_FALSE(parse_timecode("00:00:00;00", k25, t));   // drop-frame only at 29.97 / 59.94
    EXPECT_FALSE(parse_timecode("00:00:00:25", k25, t));   // frame 25 of 25
    EXPECT_FALSE(parse_timecode("00:01:00;01", k2997, t)); // a skipped number
    EXPECT_TRUE(parse_timecode("00:10:00;00", k2997, t));  // tenth minutes keep theirs
    EXPECT_FALSE(parse_timecode("1:00:00:00", k25, t));
    EXPECT_FALSE(parse_timecode("24:00:00:00", k25, t));
}

}  // namespace
}  // namespace kao
