// Screen-space flatness bounds: how far a chord (or a triangle of the inner grid) can stray from
// the bi-quartic surface on screen, from the control net alone. A quartic's second derivative is
// 12 times a convex combination of its control polygon's second differences, so |C''| <= 12 max
// |c[k+2] - 2 c[k+1] + c[k]|, and a chord over a parameter step h lies within |C''|max h^2 / 8 of
// the curve. The projection stretches a world displacement at camera point c by at most
// focal |c| / depth^2 pixels per unit, and the convex hull of the net holds the surface, so the
// largest such stretch over the net's points turns the world bound into pixels.
#pragma once
#include "surface/biquartic_patch.h"
#include "tessellate/dicing_camera.h"
#include <array>

namespace kao {

// Pixels per world unit that a displacement anywhere in the convex hull of `points` can span on
// screen at most; 0 when a point is not in front of the camera (no bound: the caller keeps the
// length rule there).
double pixels_per_unit_bound(const Vec3d* points, size_t count, const DicingCamera& camera);

// Bound on |C''| of the quartic over [0, 1] (world units).
double curve_bend(const std::array<Vec3d, 5>& curve);

// Bounds on |Puu|, |Puw| and |Pww| over the patch (world units).
struct PatchBend {
    double uu = 0, uw = 0, ww = 0;
};
PatchBend patch_bend(const BiquarticPatch& patch);

// Fewest segments that keep a chord within `tolerance_px` of a curve whose bend is `bend_px` (at
// least 1).
int flat_segments(double bend_px, double tolerance_px);

// Fewest inner-grid segments in u and w (each at least 1) that keep the grid's triangles within
// `tolerance_px` of the patch: (uu hu^2 + 2 uw hu hw + ww hw^2) / 8 <= tolerance with h = 1 / n.
std::pair<int, int> flat_grid(const PatchBend& bend_px, double tolerance_px);

}  // namespace kao
