// Face inspection images (kao build --inspect DIR): what a user looks at instead of numbers
// [S4.7]. Over both photos, the feature points and the built surface's outline as each photo's
// parallel camera sees it (front_points.png, side_points.png; the paper's Fig. 15/16); the patch
// layout over the front photo (front_patches.png; Fig. 6/9); the model rendered with its photos
// from the front, the side, a three-quarter view, the top, the back and the side the side photo
// does not show (model_*.png; Fig. 11/19; the last two where S4.8's side photo is stretched);
// which photo each part of the skin reads, red the front, green the side (photo_choice.png from
// the three-quarter view, photo_choice_back.png from behind the other side; S4.8); and
// reflection lines (zebra) on the bi-quartic C2 surface beside the same build with bicubic G1
// patches (zebra_c2.png, zebra_g1_bicubic.png; S3.5, Fig. 12), from one three-quarter camera; and
// a turntable of the built, textured face (turntable.png, inspection/turntable) [S4.7: from any direction].
#pragma once
#include "face/face_surface.h"
#include "io/decoded_photos.h"
#include "scene/shot.h"
#include <array>
#include <string>
#include <vector>

namespace kao {

// The fitted head model as a triangle mesh in the face's frame, for its outline over the photos.
struct FittedHeadMesh {
    const std::vector<Vec3d>* vertices = nullptr;
    const std::vector<std::array<int, 3>>* triangles = nullptr;
};

// With `head`, front_points.png and side_points.png also show the fitted head model's outline
// (cyan) under the surface's (yellow).
// The photos are read from `photos` (each decoded once for the whole inspection).
void write_face_inspection(const std::string& dir, const FaceInstance& face, const FaceSurface& surface,
                           DecodedPhotos& photos, const FittedHeadMesh& head = {});
// The face rendered front and three-quarter (model_front.png, model_three_quarter.png): what
// `kao expression apply --inspect` shows of a posed face.
void write_face_renders(const std::string& dir, const FaceInstance& face, const FaceSurface& surface,
                        DecodedPhotos& photos);

}  // namespace kao
