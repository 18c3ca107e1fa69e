// One way from a face file to a face: the commands' face (face_from_file, which kao build's and
// kao expression's build_face calls), a shot's face (load_shot) and kao edit's preview are the
// same surface to the bit; a still face in a shot is
// built once, and every frame and the shader binding show that one build.
#include "edit/face_preview.h"
#include "io/face_file.h"
#include "io/face_from_file.h"
#include "io/shot_file.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

const std::string kLee = std::string(KAO_SOURCE_DIR) + "/scenes/faces/lee/face.json";
const std::string kDemo = std::string(KAO_SOURCE_DIR) + "/scenes/demo/face.json";

std::vector<BiquarticPatch::Net> nets(const FaceSurface& s) {
    std::vector<BiquarticPatch::Net> out;
    for (const BiquarticPatch& p : s.patches().patches) out.push_back(p.net());
    return out;
}

TEST(FaceFromFile, EveryCommandMakesTheSameFace) {
    DecodedPhotos photos;
    const std::shared_ptr<const MadeFace> made = face_from_file(kLee, photos);
    const Shot shot = load_shot(kDemo, photos);  // the demo shot places the lee face
    ASSERT_EQ(shot.faces.size(), 1u);
    ASSERT_EQ(shot.faces[0].description().name, made->description.name);
    const auto expected = nets(*made->neutral);
    EXPECT_EQ(nets(*shot.faces[0].face->neutral), expected);
    EXPECT_EQ(made->warnings, shot.faces[0].face->warnings);
    // kao edit's preview: the same face, rendered.
    const FacePreview preview(load_face_file(kLee), photos);
    ASSERT_TRUE(preview.built());
    EXPECT_EQ(preview.warnings(), made->warnings);
    ViewRequest front;
    const Image view = preview.render(front, 48, {}, photos);
    EXPECT_EQ(view.width, 48);
}

TEST(FaceFromFile, AStillFaceIsBuiltOnceAndEveryFrameShowsThatBuild) {
    DecodedPhotos photos;
    const FaceInstance face = load_face_instance(kLee, "lee", photos);
    ASSERT_FALSE(face.animation);
    CameraKey key;
    key.position = Vec3d(0, 0, 20);
    const CameraPath camera({key}, CameraPath::Aim::LookAt, 36, 24);
    const std::shared_ptr<const FaceSurface> a = face_at(face, camera, 1), b = face_at(face, camera, 40);
    EXPECT_EQ(a.get(), face.face->neutral.get());
    EXPECT_EQ(b.get(), a.get());
    EXPECT_EQ(face.photographed().get(), a.get());  // what the binding projects the photos from
}

TEST(FaceFromFile, TheAnalyticShapeAndTheSnapAreTheCommandsChoices) {
    DecodedPhotos photos;
    FaceFileChoices analytic;
    analytic.head_model = false;
    const auto plain = face_from_file(kLee, photos, analytic);
    EXPECT_FALSE(plain->head);
    EXPECT_FALSE(plain->input.front_silhouette);
    FaceFileChoices snapped = analytic;
    snapped.snap_outline = true;
    const auto snap = face_from_file(kLee, photos, snapped);
    ASSERT_TRUE(snap->front_silhouette && snap->side_silhouette);
    EXPECT_EQ(snap->input.front_silhouette, snap->front_silhouette.get());
    EXPECT_EQ(snap->input.side_silhouette, snap->side_silhouette.get());
    EXPECT_TRUE(nets(*snap->neutral) != nets(*plain->neutral));  // the outline pulled onto the photos
}

}  // namespace
}  // namespace kao
