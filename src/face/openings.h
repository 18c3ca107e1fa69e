// Openings [S3.4; docs/ARCHITECTURE.md: Openings]: the eyes and the mouth as cut seams of the face
// surface. A seam runs along one knot line of the fine grid between two corner landmarks (en-ex,
// ch-ch) and is left open there: the patches above it (upper lid, upper lip) and below it (lower
// lid, lower lip) each come from their own copy of the C2 spline, which differs from the shared one
// only in control points whose support lies inside the opening's region. Each side is C2 with
// everything around it, the two sides meet only at the seam's end corners, and the margins can
// part: a lid rotates about the eyeball's centre, a lower lip about the jaw axis [S5.1].
#pragma once
#include "base/math.h"
#include "surface/spline_surface.h"
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace kao {

enum class OpeningKind { EyeLeft, EyeRight, Mouth };

// Where an opening sits on the face layout: the seam's knot line, its u range between the
// corners, and the region in w that its two sides may change (from above the upper side's top
// to below the lower side's bottom).
struct OpeningRegion {
    OpeningKind kind;
    std::string name;        // "eye_l", "eye_r", "mouth"
    double seam_u0 = 0, seam_u1 = 0;  // the corners' u (seam_u0 < seam_u1): the open seam
    double u0 = 0, u1 = 0;   // the region in u: the seam's, widened for the eyes to the orbit
    double seam_w = 0;       // the seam's knot line
    double top_w = 0, bottom_w = 0;
    // Control points each side may move: u support inside [u0, u1], w support in [top_w, bottom_w];
    // `seam_i`: those of `i` whose support lies inside the seam's own range, the only ones that
    // may move one side differently from the other.
    std::vector<int> i, j, seam_i;

    // How much of a side's turn acts at the row abscissa w: from 0 at the region's top (bottom)
    // edge linearly to 1 at the seam, for the upper (lower) side.
    double upper_share(double w) const { return std::clamp((w - top_w) / (seam_w - top_w), 0.0, 1.0); }
    double lower_share(double w) const { return std::clamp((bottom_w - w) / (bottom_w - seam_w), 0.0, 1.0); }
    // The turn's taper along the seam at the column abscissa u: sin(pi t), t from 0 at one corner
    // to 1 at the other, so the corners stay joined.
    double seam_taper(double u) const { return std::sin(kPi * std::clamp((u - seam_u0) / (seam_u1 - seam_u0), 0.0, 1.0)); }
};

// The three openings of the face layout, with the control points of `fine`'s grid they may move.
std::vector<OpeningRegion> opening_regions(const SplineSurface& fine);

// The landmarks that sit on a seam and belong to one side of it (solved on that side's copy):
// ps (upper lid), pi (lower lid); sto belongs to both lips. Empty when the landmark is elsewhere.
enum class SeamSide { Upper, Lower, Both };
struct SeamLandmark {
    OpeningKind opening;
    SeamSide side;
};
bool seam_landmark(const std::string& name, SeamLandmark& out);

// A margin's turn at one of its opening's corners [S3.4] (face/opening_corners): two control
// points of the margin patch next to the corner, on one side, moved along the corner's line.
struct CornerTurn {
    int ku = 0, kw = 0;     // the patch's span
    bool lower = false;     // whose patch: the lower side's, or the upper side's
    int index[2] = {0, 0};  // the control points (i + 5 j) that move
    Vec3d delta{0.0};
};

// One opening as built: the shared spline's two copies, and the turns of their margins at the
// corners (patches that no spline of the grid holds: the corners' borders are G1).
struct OpeningSides {
    const OpeningRegion* region = nullptr;
    SplineSurface upper, lower;
    std::vector<CornerTurn> turns;
};

// A pose of an opening's sides: rotations of the sides' movable control points about an axis
// (radians; positive opens: the upper side up, the lower side down), faded out toward the region's
// top and bottom and toward the corners; and a tuck that draws each margin toward `center` (a
// fraction of the distance), so a lid or lip shows thickness instead of a paper edge.
struct OpeningPose {
    Vec3d center;                // the eyeball's centre, or a point on the jaw axis
    Vec3d axis{1, 0, 0};         // rotation axis (face frame), toward the subject's left:
                                 // a positive turn about it carries a point in front downward
    double upper_angle = 0, lower_angle = 0;
    // A further turn of the lower side, not faded toward the region's bottom (tapered toward the
    // corners only), as a function of the control point's w: the jaw's share for the lower lip.
    std::function<double(double)> lower_rigid;
    double tuck = 0;
    // Lids rest on the eyeball: before turning, movable control points from `rest_above` above
    // the seam to `rest_below` below it (in w) are pushed out to at least this distance from
    // `center` (0: no rest).
    double rest_radius = 0, rest_above = 0, rest_below = 0;
};

void pose_opening(OpeningSides& sides, const OpeningPose& pose);

// The posed skin's patches: the shared spline's, with each opening's region taken from its sides
// and its margins turned at the corners; borders shared bit-for-bit except along the seams. `open_border(ku, kw)` says whether the border
// above span (ku, kw) is a seam.
std::vector<BiquarticPatch> assemble_skin(const SplineSurface& fine, const std::vector<OpeningSides>& openings);
bool is_seam_border(const std::vector<OpeningSides>& openings, const SplineSurface& fine, int ku, int kw);
// The spline whose patch is the skin over span (ku, kw): an opening's side, or `fine`.
const SplineSurface& span_surface(const std::vector<OpeningSides>& openings, const SplineSurface& fine, int ku, int kw);

// The skin at (u, w): the side's copy (with its corner turns) inside an opening's region; on a
// seam itself, the upper side's margin unless `lower` asks for the lower one.
Vec3d evaluate_skin(const SplineSurface& fine, const std::vector<OpeningSides>& openings, double u, double w,
                    bool lower = false);

}  // namespace kao
