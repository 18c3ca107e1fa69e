// Tests for the faces' shading-slot order: face * kFacePartCount + part, and back.
#include "face/face_part.h"
#include <gtest/gtest.h>
#include <set>
#include <string>

namespace kao {
namespace {

const FacePart kParts[] = {FacePart::Skin, FacePart::Cavity, FacePart::Teeth};

TEST(FacePartSlot, RoundTrip) {
    for (size_t face = 0; face < 5; ++face)
        for (FacePart part : kParts) {
            const FacePartSlot at = face_part_at(face_part_slot(face, part));
            EXPECT_EQ(at.face, face);
            EXPECT_EQ(at.part, part);
        }
    for (uint32_t slot = 0; slot < 20; ++slot) {
        const FacePartSlot at = face_part_at(slot);
        EXPECT_EQ(face_part_slot(at.face, at.part), slot);
    }
}

TEST(FacePartSlot, FacesInARowPartsInOrder) {
    EXPECT_EQ(face_part_slot(0, FacePart::Skin), 0u);
    EXPECT_EQ(face_part_slot(0, FacePart::Cavity), 1u);
    EXPECT_EQ(face_part_slot(0, FacePart::Teeth), 2u);
    EXPECT_EQ(face_part_slot(1, FacePart::Skin), kFacePartCount);
    EXPECT_EQ(face_part_slot(2, FacePart::Teeth), 2 * kFacePartCount + 2);
    std::set<uint32_t> slots;
    for (size_t face = 0; face < 4; ++face)
        for (FacePart part : kParts) slots.insert(face_part_slot(face, part));
    EXPECT_EQ(slots.size(), 4 * kFacePartCount);  // no two parts share a slot
    EXPECT_EQ(*slots.rbegin(), 4 * kFacePartCount - 1);  // and none is skipped
}

TEST(FacePartSlot, Names) {
    EXPECT_EQ(std::string(face_part_name(FacePart::Skin)), "skin");
    EXPECT_EQ(std::string(face_part_name(FacePart::Cavity)), "cavity");
    EXPECT_EQ(std::string(face_part_name(FacePart::Teeth)), "teeth");
}

}  // namespace
}  // namespace kao
