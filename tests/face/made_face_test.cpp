// make_face [S3, S4.3]: the face it makes holds its neutral build, the texture reference and the
// neck pivot taken from that build, and the head fit's warnings; a head handed to it is reused,
// not fitted again, and the surface still passes through a moved point [S3.2].
#include "face/made_face.h"
#include "face/neutral_input.h"
#include "io/decoded_photos.h"
#include "io/face_file.h"
#include "io/head_model_file.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

const std::string kLee = std::string(KAO_SOURCE_DIR) + "/scenes/faces/lee/face.json";

FaceMaking with_model(DecodedPhotos& photos, const FaceDescription& d) {
    FaceMaking how;
    how.head_model = shared_head_model().get();
    how.front_silhouette = photos.silhouette(d.photos.front);
    how.side_silhouette = photos.silhouette(d.photos.side);
    return how;
}

TEST(MadeFace, HoldsItsNeutralBuildItsTextureReferenceAndItsNeckPivot) {
    DecodedPhotos photos;
    const FaceDescription d = load_face_file(kLee);
    FaceMakingRecord record;
    const MadeFace f = make_face(d, with_model(photos, d), &record);
    ASSERT_TRUE(f.neutral && f.head);
    EXPECT_TRUE(record.head_fitted);
    EXPECT_FALSE(record.fit.vertices.empty());
    // The neutral build is the build of the neutral input with that head.
    const FaceSurface again = build_face_surface(neutral_input(f.description, f.reconstruction, f.head));
    EXPECT_EQ(again.patches().patches.size(), f.neutral->patches().patches.size());
    EXPECT_EQ(again.fine.controls(), f.neutral->fine.controls());
    const std::vector<BiquarticPatch> reference = f.neutral->patches().reference;
    ASSERT_EQ(f.reference.size(), reference.size());
    for (size_t k = 0; k < reference.size(); k += 97) EXPECT_EQ(f.reference[k].net(), reference[k].net()) << k;
    Vec3d pivot(0.0);
    for (const char* nk : {"nk_f", "nk_b", "nk_l", "nk_r"}) pivot += f.neutral->landmark_point(nk) / 4.0;
    EXPECT_EQ(f.neck_pivot, pivot);
    EXPECT_LT(f.neck_pivot.y, f.neutral->landmark_point("me").y);  // below the chin
}

TEST(MadeFace, AHeadHandedToItIsReusedAndTheSurfaceFollowsAMovedPoint) {
    DecodedPhotos photos;
    FaceDescription d = load_face_file(kLee);
    const MadeFace first = make_face(d, with_model(photos, d));
    d.photos.front.points.at("prn").x += 6;  // the nose tip moved 6 px toward the subject's left
    FaceMaking keep;
    keep.head = first.head;
    FaceMakingRecord record;
    const MadeFace moved = make_face(d, keep, &record);
    EXPECT_EQ(moved.head.get(), first.head.get());
    EXPECT_FALSE(record.head_fitted);
    const FeaturePoint* target = moved.reconstruction.find("prn");
    ASSERT_TRUE(target);
    EXPECT_NEAR(moved.neutral->landmark_point("prn").x, target->position.x, 1e-9);
    EXPECT_GT(moved.neutral->landmark_point("prn").x, first.neutral->landmark_point("prn").x + 1e-3);
}

TEST(MadeFace, PointsTheModelCannotExplainAreAmongItsWarnings) {
    DecodedPhotos photos;
    FaceDescription d = load_face_file(kLee);
    EXPECT_TRUE(make_face(d, with_model(photos, d)).warnings.empty());
    // The left eye's outer corner entered at the mouth's corner and back, on the front photo.
    std::swap(d.photos.front.points.at("ex_l"), d.photos.front.points.at("ch_l"));
    const MadeFace f = make_face(d, with_model(photos, d));
    ASSERT_FALSE(f.warnings.empty());
    const std::string& w = f.warnings.back();
    EXPECT_NE(w.find("ex_l"), std::string::npos) << w;
    EXPECT_NE(w.find("ch_l"), std::string::npos) << w;
}

TEST(MadeFace, WithoutAModelItIsBuiltFromTheAnalyticProfiles) {
    const MadeFace f = make_face(load_face_file(kLee), FaceMaking{});
    EXPECT_FALSE(f.head);
    ASSERT_TRUE(f.neutral);
    EXPECT_GT(f.neutral->face_width, 0);
}

}  // namespace
}  // namespace kao
