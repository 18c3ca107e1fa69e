// DerivativeFrame [S5.2]: the vectors a feature point's displacement is stored against: the
// surface's derivatives with respect to the layout's parameters u and w at the point's node, and
// its unit normal times a length scale. The layout is the same on every face, so the same
// (alpha, beta, gamma) decodes to the same expression on any face: on a face scaled by s every
// vector scales by s, and so does the decoded displacement.
#pragma once
#include "face/face_surface.h"
#include <string>

namespace kao {

struct DerivativeFrame {
    Vec3d su, sw;      // dS/du, dS/dw (the layout's parameters)
    Vec3d n;           // unit normal (su x sw)
    double length = 1; // the length scale that makes gamma dimensionless: the face width

    Vec3d decode(const Vec3d& abc) const { return su * abc.x + sw * abc.y + n * (abc.z * length); }
    Vec3d encode(const Vec3d& d) const;  // the (alpha, beta, gamma) with decode(...) == d
};

// The frame at a landmark's node on a built face. A node is a knot: `forward_u` / `forward_w`
// pick the derivative from the span after it (the paper's forward derivative at a patch corner)
// or before it (backward). The S3 surface is C2 at every knot, so both agree except along an
// open seam; a seam landmark (ps, pi, sto) uses its own side's surface.
DerivativeFrame derivative_frame(const FaceSurface& face, const std::string& landmark, bool forward_u, bool forward_w);

// The frame at a control point of the face's fine grid, for dense motion: the directions of the
// face's global shape (FaceSurface::global_shape) along u and w at the scale of
// kControlFrameSpans control spans each way, each of the face width's length, and their normal.
// The grid is the same on every face, so the frame at (i, j) is the same part of every face;
// taken at that scale it turns smoothly from control point to control point (the skin's own
// derivatives turn sharply where it creases), so motion transferred on it keeps its shape.
constexpr int kControlFrameSpans = 12;
DerivativeFrame control_frame(const FaceSurface& face, int i, int j);

}  // namespace kao
