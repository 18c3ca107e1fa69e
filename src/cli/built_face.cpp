// BuiltFace: the face file's path to a face made for a face command.
#include "cli/built_face.h"
#include "io/face_from_file.h"
#include "base/stopwatch.h"

namespace kao {

BuiltFace build_face(const std::string& face_path, DecodedPhotos& photos, bool snap_outline, bool head_model) {
    const Stopwatch clock;
    FaceFileChoices choices;
    choices.head_model = head_model;
    choices.snap_outline = snap_outline;
    FaceMakingRecord record;
    std::shared_ptr<const MadeFace> face = face_from_file(face_path, photos, choices, &record);
    std::string id = face->description.name;
    BuiltFace b{FaceInstance(std::move(id), std::move(face)), std::move(record), 0};
    b.seconds = clock.seconds();
    return b;
}

}  // namespace kao
