// Photo silhouettes for outline snapping [S4.2]: the subject against a plain background (the
// colour of the photo's corners); per row, the first and last pixel that differs from it.
#pragma once
#include "face/face_photos.h"
#include "face/outline.h"
#include "image/image.h"

namespace kao {

PhotoSilhouette photo_silhouette(const Image& photo, float threshold = 0.04f);
// The silhouette of a face file's photo, decoded through its colour space.
PhotoSilhouette photo_silhouette(const FacePhoto& photo);

}  // namespace kao
