// A face made from its file: the face file read (io/face_file), the photos' silhouettes decoded
// once (io/decoded_photos) and the shared head model (io/head_model_file), handed to
// face::make_face, which does the making. Every command, the shot reader and the benches call it.
#pragma once
#include "face/made_face.h"
#include "io/decoded_photos.h"
#include <memory>
#include <string>

namespace kao {

struct FaceFileChoices {
    bool head_model = true;    // false: S3.1's analytic profiles (kao build --analytic-shape)
    bool snap_outline = false; // S4.2's outline adjustment (kao build --snap-outline)
    // A head fitted to this face before, reused (kao edit while points move).
    std::shared_ptr<const FaceHead> head;
};

// The face of a description already read (kao edit reads its text itself).
std::shared_ptr<const MadeFace> face_from_description(FaceDescription description, DecodedPhotos& photos,
                                                      const FaceFileChoices& choices = {},
                                                      FaceMakingRecord* record = nullptr);
// The face of the face file at `path`.
std::shared_ptr<const MadeFace> face_from_file(const std::string& path, DecodedPhotos& photos,
                                               const FaceFileChoices& choices = {}, FaceMakingRecord* record = nullptr);

}  // namespace kao
