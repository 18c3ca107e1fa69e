// A face's head: the fit, then the net and the insides made from it.
#include "face/face_head.h"
#include "face/head_interior.h"
#include "face/head_net.h"

namespace kao {

std::shared_ptr<const FaceHead> fit_face_head(const HeadModel& model, const std::vector<FeaturePoint>& points,
                                              const FaceParameters& params, const std::vector<OutlineSample>& outline,
                                              FittedHead* fit_out) {
    FittedHead fit = fit_head(model, points, outline);
    auto head = std::make_shared<FaceHead>();
    head->net = fitted_head_net(model, fit, points);
    head->interior = head_interior(model, fit, points, params);
    if (fit_out) *fit_out = std::move(fit);
    return head;
}

}  // namespace kao
