// Face inspection images (kao build --inspect DIR): what a user looks at instead of numbers
// [S4.7]: the feature points and the built surface's patch layout drawn over both photos (the
// paper's Fig. 6/9, 15/16), and the model rendered with its photos from the front, the side, a
// three-quarter view and the top (Fig. 11/19).
#pragma once
#include "face/face_surface.h"
#include "scene/shot.h"
#include <string>

namespace kao {

void write_face_inspection(const std::string& dir, const FaceInstance& face, const FaceSurface& surface);

}  // namespace kao
