// The demo face shot at a test's frame size.
#include "support/demo_face_shot.h"
#include "io/shot_file.h"
#include <string>

namespace kao::test {

Shot demo_face_shot(int width, int height, DecodedPhotos& photos) {
    Shot shot = load_shot(std::string(KAO_SOURCE_DIR) + "/scenes/demo/face.json", photos);
    shot.format.width = width;
    shot.format.height = height;
    return shot;
}

}  // namespace kao::test
