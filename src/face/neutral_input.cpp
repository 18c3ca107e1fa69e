// The neutral build input: points, parameters and head net, as the photos give them.
#include "face/neutral_input.h"

namespace kao {

FaceBuildInput neutral_input(const FaceDescription& face, const PhotoReconstruction& rec,
                             std::shared_ptr<const SplineSurface> head_net) {
    FaceBuildInput in(rec.points);
    in.params = face.params;
    in.head_net = std::move(head_net);
    return in;
}

}  // namespace kao
