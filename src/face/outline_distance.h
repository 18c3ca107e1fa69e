// How far the built surface's outline lies from a photo's silhouette [S4.2, Fig. 16]: the report's
// front_outline_p95 and side_outline_p95 (README: kao build). The photo's side is its silhouette
// on a plain background (io/photo_silhouette: per row, the first and last subject pixel); the
// surface's side is its outline under the photo's parallel camera (surface/silhouette: the yellow
// curve of --inspect), reduced to its outer part: at every photo row the outermost crossings of
// the outline, joined row to row into two chains that meet at the top. The interior contours (the
// nose's sides, folds) are not the head's outline and are left out.
#pragma once
#include "face/face_surface.h"
#include "face/outline.h"
#include "face/photo_reconstruction.h"
#include "surface/silhouette.h"
#include <vector>

namespace kao {

// A photo's plane in world units: the front photo's (x, y), the side photo's (z, y).
enum class PhotoPlane { Front, Side };

// A range of heights (world y), inclusive.
struct HeightBand {
    double lo, hi;
};

struct OutlineSegment2 {
    Vec2d a, b;
};

// Both edges of every photo row whose height lies in one of `bands`, in the photo's plane: the
// left edge of the first subject pixel and the right edge of the last (the background/subject
// boundary), at the row's centre.
std::vector<Vec2d> silhouette_boundary(const PhotoSilhouette& photo, const PhotoMapping& m, PhotoPlane plane,
                                       const std::vector<HeightBand>& bands);

// The outer outline at `heights` (increasing or decreasing): per height, the outline's lowest and
// highest crossing in the plane's horizontal axis; consecutive ones joined, and the two chains
// joined at the topmost height that has crossings.
std::vector<OutlineSegment2> outer_outline(const std::vector<SilhouetteSegment>& outline, PhotoPlane plane,
                                           const std::vector<double>& heights);

// Each point's distance to the nearest of `outline`'s segments (infinity if there are none).
std::vector<double> distances_to_outline(const std::vector<Vec2d>& points, const std::vector<OutlineSegment2>& outline);

struct OutlineFit {
    double p95 = 0;      // of the face width
    size_t samples = 0;  // silhouette points measured
};

// The report's figure for one photo: the photo's silhouette boundary between the menton's and the
// vertex's heights (on the front photo without the ears' rows, from 0.30 face widths below the
// tragion's height to 0.25 above), each point's distance to the surface's outer outline (the skin
// as photographed) in world units, divided by the face width; the 95th percentile.
OutlineFit outline_fit(const FaceSurface& s, const PhotoMapping& m, PhotoPlane plane, const PhotoSilhouette& photo);

}  // namespace kao
