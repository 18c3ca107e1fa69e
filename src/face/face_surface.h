// The face surface build [S3.1-S3.2]: from reconstructed feature points to a C2 bi-quartic head.
// The global shape: a fitted head model's net (FaceBuildInput::head, face/face_head), or where
// none is given S3.1's profile curves through the key points (front and back profile, height,
// half-width, each a function of w interpolated between neighbouring key points) as a coarse
// spline surface, plus the face's global-shape X-Z offsets of coarse control points. S3.2: refine (exact knot
// insertion), then for every feature point move only the control points of its support, by the
// least change that puts the surface through it on the axes its photos give. Each step reads only
// nearby data, so moving one point leaves distant patches bit-for-bit unchanged. S3.3: the face
// file's local corrections are added to the solved control points. S3.4: the eyes and the mouth
// open along their seams (openings.h); behind the mouth, the oral cavity and the teeth [S4.6].
#pragma once
#include "face/eyes.h"
#include "face/face_head.h"
#include "face/face_part.h"
#include "face/face_parameters.h"
#include "face/mouth_interior.h"
#include "face/openings.h"
#include "face/outline.h"
#include "face/photo_reconstruction.h"
#include "surface/spline_surface.h"
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace kao {

struct FaceBuildInput {
    FaceBuildInput() = default;
    explicit FaceBuildInput(std::vector<FeaturePoint> p) : points(std::move(p)) {}

    std::vector<FeaturePoint> points;  // from reconstruct_points
    FaceParameters params;             // global offsets, corrections, eyes, lids, mouth, teeth
    FacePose pose;                     // [S5.1] jaw, lids and gaze on top of the parameters
    // The fitted head (face/face_head): its net is the global shape in place of S3.1's analytic
    // profiles, its insides place the eyeballs and the teeth; fitted once per face, so a rebuild
    // (a moved point, a pose, an expression) reuses it.
    std::shared_ptr<const FaceHead> head;
    // An expression blend's dense motion of the skin [S2.4, S5.2]: one displacement per control
    // point of the fine grid (i + nu * j; empty: none). The surface is built through the points
    // less the motion at their nodes, then the motion is added to every control point (the
    // openings' sides alike), so the skin between the feature points moves with them and the
    // surface passes through every (posed) point.
    std::vector<Vec3d> skin_motion;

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

// The patches of a built face, with their part and the reference patch of each (the same patch
// as the photos show the face: the photo projection reads it, so the texture stays on the skin
// when the face moves).
struct FacePatches {
    std::vector<BiquarticPatch> patches, reference;
    std::vector<FacePart> part;
};

struct FaceSurface {
    SplineSurface fine;                      // the C2 spline, closed across the openings, posed
    SplineSurface fine_photographed;         // the same as the photos show it (before the pose)
    // The global shape the S3.2 solve started from (S3.1: the fitted head's net through the
    // smoothing levels): smooth where the solve and the openings' corners crease the skin, and
    // made by the same procedure on every face, so dense motion's frames are taken on it.
    SplineSurface global_shape;
    std::vector<OpeningSides> openings;      // posed (the face file's lids and lips)
    std::vector<OpeningSides> photographed;  // as the photos show them
    MouthInterior mouth;
    std::vector<FeatureFit> fits;            // measured on the skin as photographed
    double face_width = 0;  // zy_l - zy_r on the surface (bizygomatic breadth)
    Eyeball eyes[2];        // [S4.5] the subject's left, then right eye
    JawAxis jaw;            // [S5.1]
    int eye_interference_samples = 0;  // skin inside an eyeball after the lids are posed

    const FeatureFit* fit(const std::string& name) const;
    // The posed skin, and the skin as photographed; on a seam, `lower` picks the lower margin.
    Vec3d evaluate(double u, double w, bool lower = false) const;
    Vec3d evaluate_photographed(double u, double w, bool lower = false) const;
    // A landmark's point on the skin (a seam landmark on its own side's margin).
    Vec3d landmark_point(const std::string& name, bool photographed = false) const;
    // The patches; with `reference`, also each patch as photographed (else `reference` is empty:
    // an animated face takes its reference from its neutral build).
    FacePatches patches(bool reference = true) const;
    // The skin's patches alone, posed or as photographed (`photographed`): the first
    // skin_patch_count() of patches() or of its reference, in one assembly where patches() makes two.
    std::vector<BiquarticPatch> skin_patches(bool photographed = false) const;
    // How many of those patches are skin (they come first, span (ku, kw) at ku + spans_u * kw).
    size_t skin_patch_count() const { return size_t(fine.u().spans()) * size_t(fine.w().spans()); }
    // How many patches patches() gives (skin, mouth cavity, teeth), none of them assembled.
    size_t patch_count() const;
};

FaceSurface build_face_surface(const FaceBuildInput& input);

// A skin motion (laid out as FaceBuildInput::skin_motion) as a spline on the fine grid: its value
// at (u, w) is how far the motion moves the skin's point there. Throws RenderError when the
// motion does not have one entry per control point of the grid.
SplineSurface skin_motion_spline(const std::vector<Vec3d>& motion);

}  // namespace kao
