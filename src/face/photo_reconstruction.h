// Photo reconstruction [S4.3]: 3D feature points from the front photo's (x, y) and the side
// photo's (z', y'). Assuming parallel projection, y' = a*y + b; a and b are fitted by least squares
// over the points seen on both photos, and each such point's residual is reported (a large one is
// a warning naming the point: a mis-clicked point or photos that do not match).
#pragma once
#include "face/face_photos.h"
#include <string>
#include <vector>

namespace kao {

// Which coordinates of a reconstructed point are known. A point seen on one photo only leaves one
// coordinate to the surface build (e.g. a front outline point's depth: the surface's own silhouette
// decides it, as S4.2's outline adjustment does).
enum KnownAxes : unsigned { kKnownX = 1, kKnownY = 2, kKnownZ = 4, kKnownAll = 7 };

struct FeaturePoint {
    std::string name;
    Vec3d position;        // world units (calibrated photos) or front-photo pixels, +Y up
    unsigned known = 0;    // KnownAxes
    double residual = 0;   // |y' - (a*y + b)| / a in front-photo pixels (points on both photos)
    bool mirrored = false; // a coordinate was taken from the mirror partner (hidden side)
};

// World point -> photo pixel, the inverse of the reconstruction's maps: where a surface point's
// colour is in each photo (S4.8's parallel projection back onto the surface).
struct PhotoMapping {
    double front_scale = 1, front_cx = 0, front_cy = 0;  // x_px = cx + X / s, y_px = cy - Y / s
    double side_scale = 1, side_cz = 0, side_sign = 1;   // z_px = cz + sign * Z / s_side
    double a = 1, b = 0;                                 // side y_px = a * front y_px + b
    Vec2d front_pixel(const Vec3d& p) const { return Vec2d(front_cx + p.x / front_scale, front_cy - p.y / front_scale); }
    Vec2d side_pixel(const Vec3d& p) const {
        return Vec2d(side_cz + side_sign * p.z / side_scale, a * (front_cy - p.y / front_scale) + b);
    }
};

struct PhotoReconstruction {
    double a = 1, b = 0;  // side y' = a * front y + b
    PhotoMapping mapping;
    std::vector<FeaturePoint> points;  // in landmark-table order
    std::vector<std::string> warnings;
    double midline_x = 0;
    const FeaturePoint* find(const std::string& name) const;
};

struct ReconstructionOptions {
    double residual_warning_px = 3.0;  // in front-photo pixels
};

// Throws InputError(source, ...) if fewer than two points are on both photos or the fit is
// degenerate (all such points at one height).
PhotoReconstruction reconstruct_points(const FacePhotos& photos, const std::string& source,
                                       const ReconstructionOptions& options = {});

}  // namespace kao
