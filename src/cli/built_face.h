// BuiltFace: a face file made for a face command (`kao build`, `kao expression`): the face placed
// at the origin of a shot, what its making did (the head fit), and how long it took.
#pragma once
#include "face/made_face.h"
#include "io/decoded_photos.h"
#include "scene/face_instance.h"
#include <string>

namespace kao {

struct BuiltFace {
    FaceInstance instance;
    FaceMakingRecord record;
    double seconds = 0;  // the whole making: file, photos' silhouettes, fit and build

    const MadeFace& face() const { return *instance.face; }
    const FaceSurface& surface() const { return *instance.face->neutral; }
};

// Makes the face of the file (io/face_from_file); without `head_model`, from S3.1's analytic
// profiles; `snap_outline` pulls the outline onto the photos' silhouettes. The photos are
// decoded into `photos`, which the command's inspection renders read again.
BuiltFace build_face(const std::string& face_path, DecodedPhotos& photos, bool snap_outline = false,
                     bool head_model = true);

}  // namespace kao
