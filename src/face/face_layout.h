// FaceLayout: where every landmark sits on the face surface's parameter grid [S3], the same on
// every face (which is what lets deformation data transfer between faces, S5.2), and the coarse
// and fine knot grids of the two-level build (docs/ARCHITECTURE.md: The face surface). u runs
// around the head (periodic: 0.5 the front midline, 0.75 the subject's left, 0 and 1 the back),
// w from the crown (0, a pole) down to the neck (1, open).
#pragma once
#include "base/math.h"
#include "surface/spline_surface.h"
#include <map>
#include <string>
#include <vector>

namespace kao {

struct FaceLayout {
    std::map<std::string, Vec2d> node;   // landmark -> (u, w), each a knot of the fine grid
    std::vector<double> coarse_u, coarse_w;  // S3.1 breaks (periodic u: 0 .. 1)
    // Between S3.1 and the exact S3.2 solve, two smoothing levels (each the previous one with
    // every span halved) carry the feature points' pull smoothly and locally (multilevel B-spline
    // approximation), so the exact solve on the fine grid is left with small corrections.
    std::vector<std::vector<double>> level_u, level_w;
    std::vector<double> fine_u, fine_w;      // S3.2 breaks: every landmark's u and w, a free knot
                                             // between neighbours (so supports never overlap),
                                             // and every break of the levels above
};

// The layout (computed once; the same for every face).
const FaceLayout& face_layout();

// A spline on the layout's fine grid (u periodic), every control point at the origin: the grid
// every face's fine spline, head net and skin motion share (control point (i, j) at i + nu * j).
SplineSurface fine_grid();

// The angle around the head of parameter u, from the front toward the subject's left.
inline double face_angle(double u) { return 2.0 * kPi * (u - 0.5); }

}  // namespace kao
