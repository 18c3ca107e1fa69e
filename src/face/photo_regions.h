// Named photo regions [S4.8]: boxes of the face layout's parameters (face_layout.h) that a face
// file may name instead of giving u and w, placed by the layout's landmarks so they mean the same
// on every face:
//   "neck":         below the chin (w from the menton's down to the neck's end), all the way round;
//                   by default it takes the side photo, which sees the neck whole
//   "back_of_head": behind the tragions (u from the subject's left tragion through the back to the
//                   right one), from the crown down to the menton's height
//   "face":         between the tragions, from the trichion (the hairline) down to the menton
#pragma once
#include "face/face_parameters.h"
#include <optional>
#include <string>
#include <vector>

namespace kao {

// The region of that name (its photo unset), or none.
std::optional<PhotoRegion> named_photo_region(const std::string& name);
std::vector<std::string> photo_region_names();
const PhotoRegion& neck_region();

}  // namespace kao
