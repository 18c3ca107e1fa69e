// Eyes [S4.5]: an eyeball sphere per eye, placed from that eye's corner points (en, ex), then
// checked against the skin: sampled surface points of the eye's neighbourhood inside the sphere
// are interference, and the eyeball is moved back until there is none (or reported).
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

struct EyeParameters {
    double radius_per_eye_width = 0.42;  // eyeball radius / |ex - en| (about 12 mm for 29 mm)
    double depth_per_radius = 0.55;      // centre behind the corners' midpoint, in radii
    double clearance_per_radius = 0.02;  // skin must stay this far outside the sphere
};

// The skin at a parameter (u, w) of the face layout.
using SkinFunction = std::function<Vec3d(double, double)>;

// Places an eyeball on a built face's skin. `en`/`ex` are the corner points (face frame). Skin
// where `ignore(u, w)` holds (the lids, which will rest on the eyeball) does not push it back.
Eyeball place_eyeball(const SkinFunction& skin, const std::string& side, const Vec3d& en, const Vec3d& ex,
                      const EyeParameters& params = {}, const std::function<bool(double, double)>& ignore = {});

// Skin samples around `eye` that lie inside its sphere (grown by the clearance).
int eye_interference(const SkinFunction& skin, const Eyeball& eye, double clearance);

}  // namespace kao
