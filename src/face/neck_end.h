// The neck's open end [S3.1; docs/ARCHITECTURE.md: global shape]: a bust ends in a clean cut, not
// in whatever the head model's shoulders and its slanted neck cut would bend the last rows into.
// The neck's base ring is the plane through the four neck landmarks (nk_f, nk_b, nk_l, nk_r); the
// head model is charted only above it (tools/make-head-chart), and the net's rows below it are a
// straight tube along the ring's axis, so the cut is the ring moved down the neck: level with it.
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
// rate of length per unit w there: the neck goes on as a straight tube and ends in a cut parallel
// to the ring. Rows at or above the ring are kept, so the surface stays C2 and the fit above it is
// untouched.
SplineSurface with_tube_neck(SplineSurface net, const NeckRing& ring, double ring_w);

}  // namespace kao
