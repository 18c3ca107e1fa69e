// BuiltFace: a face file taken through the whole neutral build, as the face commands need it
// (`kao build`, `kao expression`): the description, the S4.3 reconstruction, the build input
// (kept, so a posed rebuild starts from it) and the surface.
#pragma once
#include "face/face_description.h"
#include "face/face_surface.h"
#include "face/head_fit.h"
#include "face/outline.h"
#include "face/photo_reconstruction.h"
#include "io/decoded_photos.h"
#include "scene/shot.h"
#include <memory>
#include <string>

namespace kao {

struct BuiltFace {
    FaceDescription face;
    PhotoReconstruction rec;
    // The photos' silhouettes, decoded once: the head fit, --snap-outline and the outline figures.
    std::shared_ptr<const PhotoSilhouette> front_silhouette, side_silhouette;
    FittedHead head_fit;  // the head model fitted to the feature points
    FaceBuildInput input;
    FaceSurface surface;
    double seconds = 0;
};

// Loads, reconstructs, fits the head model (unless `head_model` is false: S3.1's analytic
// profiles) and builds; `snap_outline` pulls the outline onto the photos' silhouettes.
// The photos' silhouettes come from `photos`, which the command's inspection renders read again.
BuiltFace build_face(const std::string& face_path, DecodedPhotos& photos, bool snap_outline = false,
                     bool head_model = true);

// The face placed at the origin of a shot, as the inspection renders need it.
FaceInstance face_instance(const BuiltFace& b);

}  // namespace kao
