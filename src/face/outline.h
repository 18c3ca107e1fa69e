// Outline snapping [S4.2]: the paper draws the surface's outline over each photo and the user
// moves outline points until it follows the face's outline. Here the photos' silhouettes do it:
// at many heights, the surface's side points (front photo) and its front and back profile (side
// photo) are pulled onto the silhouette's edge, on the one axis that photo shows.
#pragma once
#include "face/face_photos.h"
#include "face/photo_reconstruction.h"
#include "surface/spline_surface.h"
#include <vector>

namespace kao {

// Per image row, the first and last pixel that is not background (-1 where the row is empty).
struct PhotoSilhouette {
    std::vector<double> first, last;
};

// An extra constraint for the smoothing levels of the build (not the exact solve).
struct OutlinePoint {
    Vec2d uw;
    Vec3d position;
    unsigned known = 0;  // KnownAxes: X for the front photo's outline, Z for the side photo's
};

// Outline points along the surface's silhouette rows: the heights come from `coarse` (the S3.1
// surface), the positions from the silhouettes through the photos' mapping.
std::vector<OutlinePoint> outline_points(const SplineSurface& coarse, const PhotoMapping& mapping, ShownSide shows,
                                         const PhotoSilhouette& front, const PhotoSilhouette& side);

}  // namespace kao
