// The neutral build input: points, parameters and fitted head, as the photos give them.
#include "face/neutral_input.h"

namespace kao {

FaceBuildInput neutral_input(const FaceDescription& face, const PhotoReconstruction& rec,
                             std::shared_ptr<const FaceHead> head) {
    FaceBuildInput in(rec.points);
    in.params = face.params;
    in.head = std::move(head);
    return in;
}

}  // namespace kao
