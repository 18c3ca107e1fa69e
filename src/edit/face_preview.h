// FacePreview: what `kao edit` shows of a face while its points are moved [S4.7]: the face rebuilt
// from the points placed so far (S4.3 reconstruction, the head model's fit, the S3 build), where
// the fitted head puts each point not yet placed, the surface's outline over each photo [S4.2],
// and the built face rendered from any direction, textured or as zebra stripes [S3.5], neutral or
// posed by an expression [S5]. No HTTP here: edit_server serves it.
#pragma once
#include "expression/expression.h"
#include "face/face_description.h"
#include "face/face_surface.h"
#include "face/head_fit.h"
#include "face/made_face.h"
#include "face/photo_choice.h"
#include "face/photo_reconstruction.h"
#include "io/decoded_photos.h"
#include "image/image.h"
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace kao {

// A line of the surface's outline on a photo, in its pixels.
struct PhotoSegment {
    Vec2d a, b;
};

enum class ViewKind { Textured, Zebra };

// A view of the built face: turned by yaw (about the vertical, + toward the subject's left) and
// pitch (+ from above), degrees; optionally posed by one expression of the library at `weight`.
struct ViewRequest {
    double yaw_deg = 0, pitch_deg = 0;
    ViewKind kind = ViewKind::Textured;
    std::string expression;  // "" or a library name
    double weight = 0;
    bool operator==(const ViewRequest& o) const {
        return yaw_deg == o.yaw_deg && pitch_deg == o.pitch_deg && kind == o.kind && expression == o.expression && weight == o.weight;
    }
};

class ViewRenderer;

// Where the textured views look and how much they take in: the feature points' centre and the
// head's height (vertex to chin) of a build. Kept with the head: moves keep the views' camera
// still (so a view's tessellation can be kept: edit/view_renderer), and a refit frames again.
struct ViewFraming {
    Vec3d centre{0, 0, 0};
    double head_height = 1;
};

class FacePreview {
public:
    // `face`: as read, points perhaps incomplete. Rebuilds when every point is placed; otherwise
    // fits the head to what is placed (when enough is) to predict the rest. Build errors are kept
    // (`error`), never thrown; `photos` decodes each photo once for every rebuild. With
    // `keep_head_of` (a built preview), its fitted head is kept instead of fitted again: the S3
    // build alone, milliseconds instead of the fit's second or more (S3.2 still puts the surface
    // through every moved point; only the global shape between them waits for a refit).
    FacePreview(const FaceDescription& face, DecodedPhotos& photos, bool head_model = true,
                const FacePreview* keep_head_of = nullptr);

    bool built() const { return made_ != nullptr; }
    // Whether the head was fitted to these very points (not kept from an earlier preview).
    bool head_fitted() const { return head_fitted_; }
    // The build's error when it failed: its message and the JSON pointer it names ("" if none).
    const std::optional<std::pair<std::string, std::string>>& error() const { return error_; }
    const std::vector<std::string>& warnings() const { return warnings_; }
    // Where the fitted head puts each landmark not placed on a photo (front: true), in its pixels.
    const std::map<std::string, Vec2d>& predicted(bool front) const { return front ? front_guess_ : side_guess_; }
    // The built surface's outline as each photo's camera sees it (empty until built): made on
    // the first call (both photos'), from one thread at a time (the session's), so that a move's
    // view can start rendering before it.
    const std::vector<PhotoSegment>& outline(bool front) const;
    double outline_seconds() const { return outline_seconds_; }
    double seconds() const { return seconds_; }
    // Where the rebuild's time went: "head_fit" (the model fitted to the points and outlines),
    // "surface" (the S3 build), "photo_choice" (when made), seconds.
    const std::map<std::string, double>& stage_seconds() const { return stages_; }

    // The built face rendered `size` pixels square (needs built()), the textured views with the
    // renderer's fast preview settings (render/preview_fast.h: a move's view in tens of
    // milliseconds) framed by framing(). With `kept`, a textured view goes through it: the same
    // image, with the tessellation work of the builds it rendered before kept where it holds.
    Image render(const ViewRequest& view, int size, const std::map<std::string, Expression>& library,
                 DecodedPhotos& photos, ViewRenderer* kept = nullptr) const;
    const ViewFraming& framing() const { return framing_; }

private:
    void predict_unplaced(const FittedHead& fit, const HeadModel& model);

    FaceDescription face_;
    PhotoReconstruction rec_;
    std::shared_ptr<const MadeFace> made_;  // null until every point is placed and the build succeeds
    // The photo choice [S4.8] the view's skin reads: made with the head's fit and kept with the
    // head (a move shifts it little; the refit makes it again).
    std::shared_ptr<const PhotoChoice> choice_;
    ViewFraming framing_;  // made with the head's fit and kept with the head, as the photo choice
    mutable std::once_flag outlined_;
    mutable std::vector<PhotoSegment> outline_[2];  // front, side
    mutable double outline_seconds_ = 0;
    std::optional<std::pair<std::string, std::string>> error_;
    std::vector<std::string> warnings_, head_warnings_;
    bool head_fitted_ = false;
    std::map<std::string, Vec2d> front_guess_, side_guess_;
    double seconds_ = 0;
    std::map<std::string, double> stages_;
};

// Whether every landmark the table puts on the face's photos is placed.
bool all_points_placed(const FaceDescription& face);

}  // namespace kao
