// A built face's parts and the order of their shading slots: each face has kFacePartCount slots
// in a row, one per part in FacePart order, the faces one after another.
#pragma once
#include <cstddef>
#include <cstdint>

namespace kao {

// What each patch of a built face is.
enum class FacePart : uint32_t { Skin = 0, Cavity = 1, Teeth = 2 };
constexpr uint32_t kFacePartCount = 3;

// The part's name in kao's files and exports: "skin", "cavity", "teeth".
constexpr const char* face_part_name(FacePart part) {
    constexpr const char* kNames[kFacePartCount] = {"skin", "cavity", "teeth"};
    return kNames[uint32_t(part)];
}

// One part of one face: the face by its index among a shot's faces.
struct FacePartSlot {
    size_t face = 0;
    FacePart part = FacePart::Skin;
};

// The slot of a face's part counted from the first face's skin (the shot's slots add their
// surfaces before it: scene's face_slot): face * kFacePartCount + part.
constexpr uint32_t face_part_slot(size_t face, FacePart part) {
    return uint32_t(face * kFacePartCount + uint32_t(part));
}
// The face and part of a slot counted the same way: face_part_slot's inverse.
constexpr FacePartSlot face_part_at(uint32_t slot) {
    return {size_t(slot / kFacePartCount), FacePart(slot % kFacePartCount)};
}

}  // namespace kao
