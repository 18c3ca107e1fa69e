// Photo silhouettes for outline snapping [S4.2]: the subject against a plain background (the
// colour of the photo's corners); per row, the first and last pixel that differs from it.
#pragma once
#include "face/outline.h"
#include "render/image.h"

namespace kao {

PhotoSilhouette photo_silhouette(const Image& photo, float threshold = 0.04f);

}  // namespace kao
