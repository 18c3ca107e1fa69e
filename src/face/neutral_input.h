// The neutral build input of a face [S3]: its reconstructed feature points, its face file's
// parameters and its fitted head (net, eyeballs, dental arch), nothing posed. Every neutral
// build starts here: `kao build` (cli/built_face), a shot's faces (scene::neutral_input) and the
// bench.
#pragma once
#include "face/face_description.h"
#include "face/face_head.h"
#include "face/face_surface.h"
#include "face/photo_reconstruction.h"
#include <memory>

namespace kao {

// `head`: the head model fitted to the face (face/face_head); null builds the global shape from
// S3.1's analytic profiles.
FaceBuildInput neutral_input(const FaceDescription& face, const PhotoReconstruction& rec,
                             std::shared_ptr<const FaceHead> head);

}  // namespace kao
