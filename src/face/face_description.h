// FaceDescription: a face as its face file gives it: the photos with their feature points [S4.2].
// (The S3 build's correction data, eyes, teeth and texture choices join it with the surface build.)
#pragma once
#include "face/face_photos.h"
#include <string>

namespace kao {

struct FaceDescription {
    std::string path;  // the face file, for messages
    std::string name;
    FacePhotos photos;
};

}  // namespace kao
