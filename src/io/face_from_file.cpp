// The face file, its photos' silhouettes and the head model, handed to make_face.
#include "io/face_from_file.h"
#include "io/face_file.h"
#include "io/head_model_file.h"

namespace kao {

std::shared_ptr<const MadeFace> face_from_description(FaceDescription description, DecodedPhotos& photos,
                                                      const FaceFileChoices& choices, FaceMakingRecord* record) {
    FaceMaking how;
    std::shared_ptr<const HeadModel> model;
    if (choices.head_model && !choices.head) {
        model = shared_head_model();
        how.head_model = model.get();
    }
    how.head = choices.head;
    const bool fit_outline = how.head_model && description.params.head_outline;
    if (fit_outline || choices.snap_outline) {
        how.front_silhouette = photos.silhouette(description.photos.front);
        how.side_silhouette = photos.silhouette(description.photos.side);
    }
    how.snap_outline = choices.snap_outline;
    return std::make_shared<const MadeFace>(make_face(std::move(description), how, record));
}

std::shared_ptr<const MadeFace> face_from_file(const std::string& path, DecodedPhotos& photos,
                                               const FaceFileChoices& choices, FaceMakingRecord* record) {
    return face_from_description(load_face_file(path), photos, choices, record);
}

}  // namespace kao
