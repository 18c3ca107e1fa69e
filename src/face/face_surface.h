// The face surface build [S3.1-S3.2]: from reconstructed feature points to a C2 bi-quartic head.
// S3.1: profile curves through the key points (front and back profile, height, half-width, each
// a function of w interpolated between neighbouring key points) give a coarse spline surface,
// plus the face's global-shape X-Z offsets of coarse control points. S3.2: refine (exact knot
// insertion), then for every feature point move only the control points of its support, by the
// least change that puts the surface through it on the axes its photos give. Each step reads only
// nearby data, so moving one point leaves distant patches bit-for-bit unchanged.
#pragma once
#include "face/eyes.h"
#include "face/outline.h"
#include "face/photo_reconstruction.h"
#include "surface/spline_surface.h"
#include <map>
#include <string>
#include <vector>

namespace kao {

struct FaceBuildInput {
    FaceBuildInput() = default;
    explicit FaceBuildInput(std::vector<FeaturePoint> p) : points(std::move(p)) {}

    std::vector<FeaturePoint> points;  // from reconstruct_points
    // S3.1 global-shape correction data: X-Z offsets of coarse control points (i, j).
    std::map<std::pair<int, int>, Vec2d> global_offsets;
    // S4.2's outline adjustment (--snap-outline): silhouettes of the photos, and the mapping.
    const PhotoSilhouette* front_silhouette = nullptr;
    const PhotoSilhouette* side_silhouette = nullptr;
    PhotoMapping mapping;
    ShownSide shows = ShownSide::Right;
};

struct FeatureFit {
    std::string name;
    Vec3d target;      // the reconstructed point (only its known axes are constraints)
    Vec3d on_surface;  // the surface at the landmark's node
    unsigned known = 0;
    double residual = 0;  // distance over the known axes
};

struct FaceSurface {
    SplineSurface fine;
    std::vector<FeatureFit> fits;
    double face_width = 0;  // zy_l - zy_r on the surface (bizygomatic breadth)
    Eyeball eyes[2];        // [S4.5] the subject's left, then right eye
    const FeatureFit* fit(const std::string& name) const;
};

FaceSurface build_face_surface(const FaceBuildInput& input);

}  // namespace kao
