// FaceDescription: a face as its face file gives it: the photos with their feature points [S4.2].
// and the build's choices: correction data, eyes, lids, mouth, teeth and texture (FaceParameters).
#pragma once
#include "face/face_parameters.h"
#include "face/face_photos.h"
#include <string>

namespace kao {

struct FaceDescription {
    std::string path;  // the face file, for messages
    std::string name;
    FacePhotos photos;
    FaceParameters params;
};

}  // namespace kao
