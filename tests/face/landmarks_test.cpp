// The landmark table [S2, S4.2]: names unique, pairs complete, the paper's photo counts.
#include "face/landmarks.h"
#include <gtest/gtest.h>
#include <set>

namespace kao {
namespace {

TEST(Landmarks, NamesAreUniqueAndPairsComplete) {
    std::set<std::string> names;
    for (const Landmark& l : landmark_table()) {
        EXPECT_TRUE(names.insert(l.name).second) << l.name;
        const std::string m = mirror_landmark(l.name);
        ASSERT_TRUE(find_landmark(m)) << l.name;
        EXPECT_EQ(l.side == Side::Medial, m == l.name) << l.name;
        EXPECT_EQ(mirror_landmark(m), l.name);
    }
    EXPECT_FALSE(find_landmark("nose"));
}

TEST(Landmarks, PhotoCountsAreThePapers) {
    // S4.2: about 41 points on the front photo and 27 on the side photo (one side shown).
    int front = 0, side = 0;
    for (const Landmark& l : landmark_table()) {
        front += l.on_front;
        side += l.on_side && l.side != Side::Left;
    }
    EXPECT_NEAR(front, 41, 3);
    EXPECT_EQ(side, 27);
    // Every point is seen on at least one photo, and S4.3 has medial points on both to fit y'.
    int both = 0;
    for (const Landmark& l : landmark_table()) {
        EXPECT_TRUE(l.on_front || l.on_side) << l.name;
        both += l.on_front && l.on_side;
    }
    EXPECT_GE(both, 10);
}

TEST(Landmarks, AttributesFollowS2) {
    EXPECT_TRUE(find_landmark("prn")->has(kFixing));        // S2.5's own example: the nose tip
    EXPECT_TRUE(find_landmark("ex_l")->has(kEyeForming));
    EXPECT_TRUE(find_landmark("ch_r")->has(kMouthForming));
    EXPECT_TRUE(find_landmark("ch_r")->has(kMoving));
    EXPECT_FALSE(find_landmark("t_l")->has(kMoving));  // the ear does not move with expressions
}

}  // namespace
}  // namespace kao
