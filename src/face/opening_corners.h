// The openings' corners [S3.4]: where an eye's lid margins meet (en, ex) and the lips' (ch_l,
// ch_r), the borders between the corner's patch and the first margin patch on either side are
// joined tangent-continuously (G1) instead of C2, so that each margin leaves the corner in its
// own direction: the lid line turns at the canthus instead of closing to a point (the paper's
// Fig. 10: A-B, B-C, D-E, E-F tangent-continuous, A-D and C-F curvature-continuous).
//
// Why this construction (docs/ARCHITECTURE.md, "Openings"): across a G1 border the margin patch's
// cross-border derivative may differ from the C2 one only by a vector in the tangent plane,
// D_B(w) = r D_A(w) + beta(w) T(w) (T the border curve's derivative). To keep the patch C2 with
// the one above it, that difference must vanish to third order at the border's far end; for a
// quartic patch beta(w) T(w) can do so only if T is constant. So each corner's line (the knot line
// through the corner, across the seam) is first made straight over the two spans beside the
// seam, by the least change of the spline's control rows there, spread smoothly over the columns
// around the corner (C2 everywhere, the corner point fixed); then the margin patch's control points next to the corner move along that
// line (beta = B3 + B4 on the upper side, B0 + B1 on the lower): exactly G1 with its neighbour,
// C2 with every other neighbour, and the margin's first leg turned.
#pragma once
#include "face/openings.h"
#include "surface/patch_network.h"
#include <vector>

namespace kao {

// Re-joins every opening's corners (after the build and after a pose): straightens each corner's
// line (on the sides and on `fine` alike), then sets each side's turns from how far the margins
// have parted.
void join_corners_g1(std::vector<OpeningSides>& openings, SplineSurface& fine);

// The turns added to a grid of skin patches (span (ku, kw) at ku + su * kw).
void apply_corner_turns(const std::vector<OpeningSides>& openings, std::vector<BiquarticPatch>& grid, int su);

// The turns' offset of one side's skin at (u, w) (zero away from the corners' margin patches).
Vec3d corner_turn_offset(const OpeningSides& opening, const SplineSurface& fine, bool lower, double u, double w);

// The G1 borders of the skin grid: four per opening (each corner, above and below its seam), as
// the margin patch's edge.
std::vector<EdgeRef> g1_corner_edges(const std::vector<OpeningSides>& openings, const SplineSurface& fine);

}  // namespace kao
