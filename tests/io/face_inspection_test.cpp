// The face inspection (kao build --inspect) decodes each of the face's two photos once: the head
// fit's silhouettes, the overlays drawn into the photos and every model, photo-choice and
// turntable render read the same DecodedPhotos (before it, the demo face's photos were decoded
// 15 and 14 times, once per binding and overlay).
#include "inspection/face_inspection.h"
#include "io/image_input.h"
#include "io/shot_file.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <filesystem>

namespace kao {
namespace {

TEST(FaceInspection, EachPhotoIsDecodedOnceForTheWholeInspection) {
    const test::ScratchDir dir("face_inspection_decodes");
    const size_t before = images_decoded();
    DecodedPhotos photos;
    const FaceInstance face =
        load_face_instance(std::string(KAO_SOURCE_DIR) + "/scenes/faces/lee/face.json", "lee", photos);
    const FaceSurface& surface = *face.face->neutral;
    EXPECT_EQ(images_decoded() - before, 2u);  // the head fit's silhouettes
    write_face_inspection(dir.path.string(), face, surface, photos);
    EXPECT_EQ(images_decoded() - before, 2u);
    EXPECT_TRUE(std::filesystem::exists(dir / "turntable.png"));
    EXPECT_TRUE(std::filesystem::exists(dir / "photo_choice_back.png"));
}

}  // namespace
}  // namespace kao
