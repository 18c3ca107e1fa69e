// Silhouette curves of patches seen in parallel projection [S4.2, Fig. 16]: where the surface
// normal is perpendicular to the view direction (the contour generator). Projected onto a photo
// they are the surface's outline, which a user compares with the photographed head's. All of the
// contour is returned, also parts another part of the surface hides (a fold under the chin).
#pragma once
#include "surface/biquartic_patch.h"
#include <vector>

namespace kao {

struct SilhouetteSegment {
    Vec3d a, b;
};

// Per patch, a grid of samples_per_patch x samples_per_patch cells; in every cell the zero
// crossings of dot(normal, view) on its edges, interpolated linearly, joined into segments
// (marching squares; a cell with four crossings pairs them by its centre's sign).
std::vector<SilhouetteSegment> silhouette_segments(const std::vector<BiquarticPatch>& patches, const Vec3d& view,
                                                   int samples_per_patch = 16);
// The same for several views at once (each view's segments, in its order): the sample grids
// are evaluated once for all of them.
std::vector<std::vector<SilhouetteSegment>> silhouette_segments(const std::vector<BiquarticPatch>& patches,
                                                                const std::vector<Vec3d>& views, int samples_per_patch = 16);

}  // namespace kao
