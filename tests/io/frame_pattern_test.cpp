// Tests for frame patterns: hash runs, printf tokens, the last-token rule and malformed tokens.
#include "io/frame_pattern.h"
#include "base/error.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

TEST(FramePattern, HashRunIsZeroPaddedToItsLength) {
    EXPECT_EQ(expand_frame_pattern("demo.####.exr", 12), "demo.0012.exr");
    EXPECT_EQ(expand_frame_pattern("demo.#.exr", 12), "demo.12.exr");
    EXPECT_EQ(expand_frame_pattern("demo.##.exr", 12345), "demo.12345.exr");
}

TEST(FramePattern, PrintfTokens) {
    EXPECT_EQ(expand_frame_pattern("demo.%04d.exr", 12), "demo.0012.exr");
    EXPECT_EQ(expand_frame_pattern("demo.%d.exr", 12), "demo.12.exr");
    EXPECT_EQ(expand_frame_pattern("demo.%4d.exr", 12), "demo.  12.exr");
    EXPECT_EQ(expand_frame_pattern("demo.%0d.exr", 7), "demo.7.exr");
}

TEST(FramePattern, NegativeFramesPadLikePrintf) {
    EXPECT_EQ(expand_frame_pattern("f.####.exr", -12), "f.-012.exr");
    EXPECT_EQ(expand_frame_pattern("f.%04d.exr", -12), "f.-012.exr");
    EXPECT_EQ(expand_frame_pattern("f.%5d.exr", -12), "f.  -12.exr");
}

TEST(FramePattern, OnlyTheLastTokenIsReplaced) {
    EXPECT_EQ(expand_frame_pattern("shot##/img.####.exr", 3), "shot##/img.0003.exr");
    EXPECT_EQ(expand_frame_pattern("v%02d/img.%04d.exr", 3), "v%02d/img.0003.exr");
    EXPECT_EQ(expand_frame_pattern("%03d.##", 3), "%03d.03");
}

TEST(FramePattern, NoTokenLeavesThePatternUnchanged) {
    EXPECT_FALSE(has_frame_token("still.exr"));
    EXPECT_EQ(expand_frame_pattern("still.exr", 5), "still.exr");
}

TEST(FramePattern, HasFrameToken) {
    EXPECT_TRUE(has_frame_token("a.#.exr"));
    EXPECT_TRUE(has_frame_token("a.%d.exr"));
    EXPECT_TRUE(has_frame_token("a.%04d.exr"));
}

TEST(FramePattern, MalformedPercentTokensThrow) {
    for (const char* bad :
         {"a.%0xd.exr", "a.%s.exr", "a.%", "a.%04", "a.%%.exr", "a.%-4d.exr", "a.%123d.exr"}) {
        EXPECT_THROW(expand_frame_pattern(bad, 1), InputError) << bad;
        EXPECT_THROW(has_frame_token(bad), InputError) << bad;
    }
}

TEST(FramePattern, MalformedTokenMessageQuotesTokenAndPattern) {
    try {
        expand_frame_pattern("renders/a.%0xd.exr", 1);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "malformed frame token \"%0x\" in \"renders/a.%0xd.exr\"; expected #### or a "
                     "printf-style %d, %4d or %04d");
    }
}

}  // namespace
}  // namespace kao
