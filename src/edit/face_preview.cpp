// FacePreview: the rebuild, the predictions and the views behind `kao edit`'s page.
#include "edit/face_preview.h"
#include "edit/view_renderer.h"
#include "base/error.h"
#include "base/stopwatch.h"
#include "face/neutral_input.h"
#include "inspection/inspection_views.h"
#include "io/face_file.h"
#include "io/face_from_file.h"
#include "io/head_model_file.h"
#include "render/preview_fast.h"
#include "surface/silhouette.h"
#include <algorithm>
#include <cmath>

namespace kao {

namespace {

// The direction each photo's parallel camera looks from (toward it from the head) [S4.2].
Vec3d photo_view(const PhotoMapping& m, bool front) { return front ? Vec3d(0, 0, 1) : Vec3d(m.side_sign < 0 ? 1 : -1, 0, 0); }

// The view direction of a yaw and pitch in degrees: yaw 0, pitch 0 is the front.
Vec3d view_direction(double yaw_deg, double pitch_deg) {
    const double yaw = radians(yaw_deg), pitch = radians(std::clamp(pitch_deg, -85.0, 85.0));
    return Vec3d(std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch));
}

// A photo's silhouette segments in its pixels.
std::vector<PhotoSegment> photo_pixels(const std::vector<SilhouetteSegment>& segments, const PhotoMapping& m, bool front) {
    std::vector<PhotoSegment> out;
    for (const SilhouetteSegment& seg : segments)
        out.push_back(front ? PhotoSegment{m.front_pixel(seg.a), m.front_pixel(seg.b)}
                            : PhotoSegment{m.side_pixel(seg.a), m.side_pixel(seg.b)});
    return out;
}

// The face's skin (no mouth interior) with reflection lines, unlit, framed on the face a little
// wider than the inspection's zebra (which cuts the nose off in a three-quarter view).
Image render_zebra(const FaceInstance& face, const FaceSurface& s, const Vec3d& dir, int size) {
    Shot shot = view_shot(face, s, face_centre(s), dir, 1.3);
    shot.format = Format{size, size, 1.0};
    shot.settings.samples = 4;
    return film_image(render_zebra_view(std::move(shot), face, s.skin_patches()));
}

}  // namespace

bool all_points_placed(const FaceDescription& face) {
    for (const Landmark& l : landmark_table())
        for (bool front : {true, false})
            if (entered_on(l, front, face.photos.shows) && !(front ? face.photos.front : face.photos.side).points.count(l.name))
                return false;
    return true;
}

FacePreview::FacePreview(const FaceDescription& face, DecodedPhotos& photos, bool head_model,
                         const FacePreview* keep_head_of)
    : face_(face), head_fitted_(!head_model) {
    const Stopwatch clock;
    if (!all_points_placed(face_)) {
        // Still being placed: suggestions once the head can be fitted (two points on both photos
        // for S4.3, four for the fit); until then, none and no error.
        try {
            rec_ = reconstruct_points(face_.photos, face_.path);
            if (head_model) {
                const std::shared_ptr<const HeadModel> model = shared_head_model();
                predict_unplaced(fit_head(*model, rec_.points), *model);
            }
        } catch (const InputError&) {
        }
    } else {
        try {
            const bool keep = head_model && keep_head_of && keep_head_of->built() && keep_head_of->made_->head;
            FaceFileChoices choices;
            choices.head_model = head_model;
            if (keep) choices.head = keep_head_of->made_->head;
            FaceMakingRecord record;
            made_ = face_from_description(face_, photos, choices, &record);
            rec_ = made_->reconstruction;
            head_fitted_ = record.head_fitted || !head_model;
            head_warnings_ = keep ? keep_head_of->head_warnings_ : record.fit.warnings;
            warnings_ = rec_.warnings;
            warnings_.insert(warnings_.end(), head_warnings_.begin(), head_warnings_.end());
            stages_["head_fit"] = record.head_fit_seconds;
            stages_["surface"] = record.surface_seconds;
            const FaceSurface& surface = *made_->neutral;
            framing_ = keep ? keep_head_of->framing_ : ViewFraming{points_centre(surface), head_height(surface)};
            if (keep) choice_ = keep_head_of->choice_;
            if (!choice_) {
                const Stopwatch choosing;
                choice_ = std::make_shared<const PhotoChoice>(choose_photos(photographed_skin(surface), face_.params.texture));
                stages_["photo_choice"] = choosing.seconds();
            }
        } catch (const InputError& e) {
            error_ = {{e.what(), e.where()}};
        } catch (const std::exception& e) {
            error_ = {{e.what(), ""}};
        }
    }
    seconds_ = clock.seconds();
}

void FacePreview::predict_unplaced(const FittedHead& fit, const HeadModel& model) {
    const Eigen::VectorXd shape = model.shape(fit.identity, fit.expression);
    for (const Landmark& l : landmark_table()) {
        if (!model.landmarks.count(l.name)) continue;
        const Vec3d world = fit.to_world(model.landmark(shape, l.name));
        if (entered_on(l, true, face_.photos.shows) && !face_.photos.front.points.count(l.name))
            front_guess_[l.name] = rec_.mapping.front_pixel(world);
        if (entered_on(l, false, face_.photos.shows) && !face_.photos.side.points.count(l.name))
            side_guess_[l.name] = rec_.mapping.side_pixel(world);
    }
}

const std::vector<PhotoSegment>& FacePreview::outline(bool front) const {
    std::call_once(outlined_, [this] {
        if (!made_) return;
        const Stopwatch clock;
        // The skin as photographed, seen by both photos' cameras.
        const PhotoMapping& m = rec_.mapping;
        const auto segments = silhouette_segments(made_->neutral->skin_patches(true), {photo_view(m, true), photo_view(m, false)}, 4);
        outline_[0] = photo_pixels(segments[0], m, true);
        outline_[1] = photo_pixels(segments[1], m, false);
        outline_seconds_ = clock.seconds();
    });
    return outline_[front ? 0 : 1];
}

Image FacePreview::render(const ViewRequest& view, int size, const std::map<std::string, Expression>& library,
                          DecodedPhotos& photos, ViewRenderer* kept) const {
    if (!made_) throw InputError(face_.path, "", "the face is not built yet");
    std::shared_ptr<const FaceSurface> shown = made_->neutral;
    if (!view.expression.empty() && view.weight != 0) {
        const auto e = library.find(view.expression);
        if (e == library.end()) throw InputError("view", "expression", "no expression \"" + view.expression + "\" in the library");
        shown = std::make_shared<const FaceSurface>(build_face_surface(posed_input(made_->input, *made_->neutral, {{&e->second, view.weight}})));
    }
    FaceInstance face(face_.name, made_);
    face.photo_choice = choice_;
    const Vec3d dir = view_direction(view.yaw_deg, view.pitch_deg);
    if (view.kind == ViewKind::Zebra) return render_zebra(face, *shown, dir, size);
    Shot view_of_face = view_shot(face, framing_.head_height, framing_.centre, dir, 1.6);  // framed on the neutral face
    view_of_face.format = Format{size, size, 1.0};
    make_preview_fast(view_of_face.settings);
    const Shot shot = face_view_shot(std::move(view_of_face), face, std::move(shown), SkinShading::Photo);
    return kept ? kept->render(shot, photos) : render_face_view(shot, photos);
}

}  // namespace kao
