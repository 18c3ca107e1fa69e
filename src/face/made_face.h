// MadeFace and make_face: the one way from a face file's description to a face [S3, S4.3]: the
// feature points reconstructed from the photos, the head model fitted to them (and to the photos'
// outlines), and the neutral build. kao build, kao expression, kao export, kao edit, a shot's
// faces, the benches and the tests all make their faces here.
#pragma once
#include "face/face_description.h"
#include "face/face_head.h"
#include "face/face_surface.h"
#include "face/head_fit.h"
#include "face/outline.h"
#include "face/photo_reconstruction.h"
#include <memory>
#include <string>
#include <vector>

namespace kao {

struct HeadModel;

// A face made from its face file. Immutable once made, and shared: every instance of the face in
// a shot, every frame's rebuild and every view starts from the same one.
struct MadeFace {
    FaceDescription description;
    PhotoReconstruction reconstruction;  // the S4.3 points and the photos' mapping
    // The fitted head (net, eyeballs, dental arch); null when the face is built from S3.1's
    // analytic profiles instead of the head model.
    std::shared_ptr<const FaceHead> head;
    // The photos' silhouettes the face was made with (null when it needed none): the head fit's
    // outlines, the S4.2 snap and the outline figures.
    std::shared_ptr<const PhotoSilhouette> front_silhouette, side_silhouette;
    // The neutral build input; a posed rebuild starts from it. With the outline snap asked for,
    // it points at the silhouettes above.
    FaceBuildInput input;
    std::shared_ptr<const FaceSurface> neutral;  // never null
    // The neutral build's patches as photographed: every frame's texture reference (Pref), so the
    // photos stay on the skin however expressions move it.
    std::vector<BiquarticPatch> reference;
    // The centre of the neutral build's neck landmarks nk_f, nk_b, nk_l, nk_r: the point a
    // capture take's head turn rotates the face about.
    Vec3d neck_pivot{0, 0, 0};
    // The reconstruction's warnings, then the head fit's (points the model cannot explain).
    std::vector<std::string> warnings;
};

// How a face is made besides its description.
struct FaceMaking {
    // The model fitted to the face's points; null (with no `head` either): S3.1's analytic profiles.
    const HeadModel* head_model = nullptr;
    // A head fitted to this face before: reused instead of fitted again (kao edit, while points
    // move: the S3 build alone still puts the surface through every moved point).
    std::shared_ptr<const FaceHead> head;
    // The photos' silhouettes: the fit's outlines when the face file asks for them
    // (params.head_outline; then both are needed) and the snap's.
    std::shared_ptr<const PhotoSilhouette> front_silhouette, side_silhouette;
    bool snap_outline = false;  // S4.2's outline adjustment of the neutral build (--snap-outline)
};

// What making a face did, for reports and benches.
struct FaceMakingRecord {
    FittedHead fit;             // the head model's fit (empty when a head was reused or none fitted)
    bool head_fitted = false;   // the model was fitted here
    double reconstruction_seconds = 0, head_fit_seconds = 0, surface_seconds = 0;
};

// Makes the face. Bad points are an InputError naming the face file (and its point); a face the
// model cannot be fitted to is an InputError at the face file's "/photos".
MadeFace make_face(FaceDescription description, const FaceMaking& how, FaceMakingRecord* record = nullptr);

// The head model fitted to a reconstructed face and, when its face file asks for them, to its
// photos' outlines (the rows of a silhouette that reach the photo's border are left out: there
// the background is not plain, or the head is cut). `fit` receives the fit.
std::shared_ptr<const FaceHead> fit_face_head(const HeadModel& model, const FaceDescription& face,
                                              const PhotoReconstruction& rec, const PhotoSilhouette* front,
                                              const PhotoSilhouette* side, FittedHead* fit = nullptr);

}  // namespace kao
