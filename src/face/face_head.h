// A face's fitted head as its build uses it [S3.1, S4.5, S4.6]: fitted once per face, so that a
// rebuild (a moved point, a pose, an expression) reuses it: the control net that is the face's
// global shape (face/head_net), and the skull's insides (face/head_interior: the eyeballs and the
// dental arch, which therefore stay put in the skull while expressions move the skin).
#pragma once
#include "face/eyes.h"
#include "face/mouth_interior.h"
#include "surface/spline_surface.h"
#include <memory>
#include <optional>
#include <vector>

namespace kao {

struct FaceParameters;
struct FeaturePoint;
struct FittedHead;
struct HeadModel;
struct OutlineSample;

struct HeadInterior {
    EyeSphere eyes[2];  // the subject's left, then right eye
    DentalArch dental_arch;
};

struct FaceHead {
    SplineSurface net;                     // on the fine grid
    std::optional<HeadInterior> interior;  // none: the eyes and teeth from the feature points
};

// A face's head: the model fitted to its feature points and outline (`fit` receives the fit when
// given), its net from the model's fitter (the pole at the vertex landmark "v"), and its insides.
// The model must have its chart (and fitter).
std::shared_ptr<const FaceHead> fit_face_head(const HeadModel& model, const std::vector<FeaturePoint>& points,
                                              const FaceParameters& params, const std::vector<OutlineSample>& outline = {},
                                              FittedHead* fit = nullptr);

}  // namespace kao
