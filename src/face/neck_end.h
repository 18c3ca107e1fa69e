// The neck's end [S3.1; docs/ARCHITECTURE.md: global shape]: a bust ends in a closed neck, not in
// whatever the head model's shoulders and its slanted neck cut would bend the last rows into, and
// not open (issue 27: from below the chin, the camera looked into the head). The neck's base ring
// is the plane through the four neck landmarks (nk_f, nk_b, nk_l, nk_r); the head model is charted
// only above it (tools/make-head-chart), and the net's rows below it are a straight tube along the
// ring's axis that rounds off into a pole on the axis: a flat bottom level with the ring.
#pragma once
#include "base/math.h"
#include "surface/spline_surface.h"

namespace kao {

// The plane n . p = offset through the neck's base ring, n pointing up the neck.
struct NeckRing {
    Vec3d normal{0.0};
    double offset = 0;
    // How far `p` is above the ring (negative below), along the neck.
    double height(const Vec3d& p) const { return normal.dot(p) - offset; }
};

// The ring through the four neck landmarks' positions: their mean, the normal across the ring's
// two diagonals (front to back, left to right).
NeckRing neck_ring(const Vec3d& front, const Vec3d& back, const Vec3d& left, const Vec3d& right);

// `net` with every control row whose Greville abscissa lies below `ring_w` (the layout's w of the
// neck landmarks) replaced by the last row above it moved down `ring`'s axis, at the net's own mean
// rate of length per unit w there: the neck goes on as a straight tube. Its last row is then one
// point on the axis and the row before it the tube's section drawn in halfway, both level with
// the tube's end, so the neck closes in a flat, rounded-off bottom (G1 at the pole, as at the
// crown). Rows at or above the ring are kept, so the surface stays C2 and the fit above it is
// untouched.
SplineSurface with_closed_neck(SplineSurface net, const NeckRing& ring, double ring_w);

}  // namespace kao
