// Test support: the demo face shot (scenes/demo/face.json) loaded as `kao render` loads it, its
// photos decoded into `photos`, at a test's own frame size.
#pragma once
#include "io/decoded_photos.h"
#include "scene/shot.h"

namespace kao::test {

Shot demo_face_shot(int width, int height, DecodedPhotos& photos);

}  // namespace kao::test
