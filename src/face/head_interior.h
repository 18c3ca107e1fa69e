// What the fitted head says about the face's insides [S4.5, S4.6]: the eyeballs from its lid
// margins and the dental arch from its lips' inner line (the model's openings, face/head_openings).
// Both are taken from the head's identity alone (its expression weights, such as closed eyes or a
// parted mouth, set to 0: eyeballs and teeth belong to the skull) and then moved by how far the
// feature points round each opening lie from the fitted head, so that they sit where kao's lids
// and lips, which pass through those points, are.
#pragma once
#include "face/face_head.h"
#include "face/face_parameters.h"
#include "face/head_fit.h"
#include <vector>

namespace kao {

// The sphere of `radius` whose surface comes closest, in least squares, to `ring` (an eye's lid
// margins): fixed Gauss-Newton steps from behind the ring's centroid.
EyeSphere sphere_through_ring(const std::vector<Vec3d>& ring, double radius);

// The eyeballs (EyeParameters::model_radius_cm, at the fit's scale) and the dental arch
// (TeethParameters' proportions of the head's mouth width; the fronts `lip_gap` behind the lips'
// inner line, the curve the lips' at the front) of a fitted head, in the fit's world frame.
HeadInterior head_interior(const HeadModel& model, const FittedHead& fit, const std::vector<FeaturePoint>& points,
                           const FaceParameters& params);


}  // namespace kao
