// The mouth's interior [S3.4, S4.6]: a closed, dark oral-cavity surface behind the lips, so that
// the mouth opening never shows the inside of the head, and the upper and lower rows of teeth in
// it, swept along a dental arch: the fitted head's (face/head_interior: along its lips' inner
// line, fixed to the skull) or, without one, the arch the mouth's corner and stomion points give.
// All three are C2 quartic spline surfaces like the skin, so they tessellate and render the same
// way.
#pragma once
#include "face/face_parameters.h"
#include "surface/spline_surface.h"
#include <functional>
#include <optional>

namespace kao {

// The jaw's rotation axis [S5.1]: near the temporomandibular joints, a little below and in front
// of the tragion points.
struct JawAxis {
    Vec3d point;               // on the axis, in the mid-sagittal plane
    Vec3d direction{1, 0, 0};  // from the subject's right to left
    // A point turned about the axis: a positive angle carries the chin down.
    Vec3d turn(const Vec3d& p, double angle) const {
        return point + rotate_about(p - point, direction.normalized(), angle);
    }
};
JawAxis jaw_axis(const Vec3d& t_l, const Vec3d& t_r, double face_width);

// How much of the jaw's turn a point of the face layout at (u, w) takes [S5.1]: nothing from the
// lips' seam up, all of it over the chin (from a little below the lower lip to under the chin),
// fading out down the neck and back toward the ears.
double jaw_weight(double u, double w);

// Turns the control points of `s` about the jaw axis by `angle` (radians) times their jaw weight
// (at their Greville abscissae).
void turn_jaw(SplineSurface& s, const JawAxis& jaw, double angle);

// One row's curve [S4.6], seen from above: z = front.z - curvature x^2 - quartic x^4 about the
// front's x, out to `half_width` either side (the molars). The curvature is the lips' curve at
// the front; the quartic term carries the row back to the molars.
struct ArchCurve {
    Vec3d front;  // the incisors' front at the midline; y is their cutting edge
    double half_width = 0, curvature = 0, quartic = 0;
    // The curve `a` of the way from its middle to one end (-1 right .. 1 left), at y = 0, and its
    // tangent there (toward +a, not normalised).
    Vec3d point(double a) const;
    Vec3d tangent(double a) const;
    double depth() const;  // from the front back to the molars
};

// Where the rows sit about the lips' meeting line (the stomion's height), shared by both arches:
// the upper incisors' edge kUpperEdgeBelowLips of the mouth's width below it, the lower's
// kLowerEdgeBelowLips (an overbite); the lower row kLowerRowScale of the upper's width and depth,
// kLowerRowBehind of the teeth's thickness behind it.
constexpr double kUpperEdgeBelowLips = 0.03, kLowerEdgeBelowLips = 0.01;
constexpr double kLowerRowScale = 0.92, kLowerRowBehind = 0.6;

// The dental arch: the upper and lower rows' curves, and the mouth's width (the size that
// TeethParameters' proportions are of).
struct DentalArch {
    ArchCurve upper, lower;
    double width = 0;
};

// The parabolic arch that the corner points and the stomion give (TeethParameters' depth, arch
// width and arch depth as fractions of the corners' distance).
DentalArch arch_from_corners(const Vec3d& ch_l, const Vec3d& ch_r, const Vec3d& sto, const TeethParameters& teeth);

struct MouthInterior {
    SplineSurface cavity;                // closed (poles at both ends), facing outward
    std::optional<SplineSurface> teeth[2];  // upper, lower (closed tubes along the dental arch)
    int interference_samples = 0;        // skin samples inside the cavity after fitting it
    int teeth_interference_samples = 0;  // teeth samples in front of the skin after placing them
};

// `skin(u, w)` samples the skin near the mouth so that the cavity is shrunk until it stays
// inside and the teeth rows are stepped back until none of them is in front of it; the lower
// teeth turn with the lower lip about the jaw axis by `jaw_angle` (radians).
MouthInterior build_mouth_interior(const DentalArch& arch, const JawAxis& jaw, double jaw_angle,
                                   const TeethParameters& teeth, const std::function<Vec3d(double, double)>& skin);

}  // namespace kao
