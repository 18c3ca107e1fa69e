// The turntable (kao build --inspect: turntable.png): the built face, textured by its photos and
// lit as a shot renders it, from four directions around the vertical axis in one image [S4.7:
// the face checked from any direction].
#pragma once
#include "face/face_surface.h"
#include "io/decoded_photos.h"
#include "scene/shot.h"
#include <string>

namespace kao {

// The camera's angles about +Y, left to right in the image: 0 the front (camera on +Z), 90 the
// subject's left (camera on +X), 180 the back, 270 the subject's right.
constexpr double kTurntableDegrees[4] = {0, 90, 180, 270};

void write_turntable(const std::string& path, const FaceInstance& face, const FaceSurface& surface, DecodedPhotos& photos);

}  // namespace kao
