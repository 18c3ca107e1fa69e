// Eyes [S4.5]: an eyeball sphere per eye, started from the face's fitted head (its lid margins:
// face/head_interior) or, without one, from that eye's corner points (en, ex); then checked
// against the skin: sampled surface points of the eye's neighbourhood inside the sphere are
// interference, and the eyeball is moved back until there is none (or reported).
#pragma once
#include "base/math.h"
#include <functional>
#include <string>

namespace kao {

struct Eyeball {
    std::string side;   // "l" or "r": the subject's left or right eye
    Vec3d center;       // face frame
    double radius = 0;
    Vec3d forward{0, 0, 1};  // the gaze at rest: the face's front
    int interference_samples = 0;  // skin samples still inside the sphere after placement
};

// An eyeball's sphere before it is settled against the skin.
struct EyeSphere {
    Vec3d center;
    double radius = 0;
};

struct EyeParameters {
    // The corner placement (a face without a fitted head: --analytic-shape):
    double radius_per_eye_width = 0.42;  // eyeball radius / |ex - en| (about 12 mm for 29 mm)
    double depth_per_radius = 0.55;      // centre behind the corners' midpoint, in radii
    // From the fitted head: the eyeball's radius in the model's centimetres (an adult eye is
    // about 24 mm across), scaled with the fitted head.
    double model_radius_cm = 1.2;
    double clearance_per_radius = 0.02;  // skin must stay this far outside the sphere
};

// The sphere that the corner parameters give: `radius_per_eye_width` of |ex - en|, its centre
// `depth_per_radius` radii behind the corners' midpoint.
EyeSphere eyeball_from_corners(const Vec3d& en, const Vec3d& ex, const EyeParameters& params = {});

// The skin at a parameter (u, w) of the face layout.
using SkinFunction = std::function<Vec3d(double, double)>;

// Places an eyeball on a built face's skin, starting from `start` (face frame) and stepping it
// back along the face's axis until no skin sample of the eye's neighbourhood is inside it. Skin
// where `ignore(u, w)` holds (the lids, which will rest on the eyeball) does not push it back.
Eyeball place_eyeball(const SkinFunction& skin, const std::string& side, const EyeSphere& start,
                      const EyeParameters& params = {}, const std::function<bool(double, double)>& ignore = {});

// Skin samples around `eye` that lie inside its sphere (grown by the clearance).
int eye_interference(const SkinFunction& skin, const Eyeball& eye, double clearance);

}  // namespace kao
