// Test support: a synthetic head (an ellipsoid in metres with a nose) with every landmark where
// the face layout's chart puts it, seen on calibrated photos, so positions come back in metres.
#pragma once
#include "face/face_photos.h"
#include "face/face_surface.h"
#include <map>
#include <string>

namespace kao::test {

Vec3d synthetic_head_point(double u, double w);
std::map<std::string, Vec3d> synthetic_landmarks();
FacePhotos photos_of(const std::map<std::string, Vec3d>& world);
// The build input of the synthetic head (default parameters).
FaceBuildInput synthetic_face_input();
// The same with its lids opened (20 degrees up, 5 down) and its lips parted (6 degrees) [S3.4].
FaceBuildInput opened_synthetic_face_input();

}  // namespace kao::test
