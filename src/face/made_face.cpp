// make_face: reconstruction [S4.3], head fit [S3.1, S4.5, S4.6] and neutral build [S3], in that order.
#include "face/made_face.h"
#include "base/error.h"
#include "face/head_outline.h"
#include "face/neutral_input.h"
#include "base/stopwatch.h"
#include <cmath>

namespace kao {

namespace {

// A photo's silhouette without the rows that reach the photo's border.
PhotoSilhouette outline_rows(const PhotoSilhouette& s, int photo_width) {
    PhotoSilhouette out = s;
    for (size_t r = 0; r < out.first.size(); ++r)
        if (out.first[r] <= 0 || out.last[r] >= photo_width - 1) out.first[r] = out.last[r] = -1;
    return out;
}

}  // namespace

std::shared_ptr<const FaceHead> fit_face_head(const HeadModel& model, const FaceDescription& face,
                                              const PhotoReconstruction& rec, const PhotoSilhouette* front,
                                              const PhotoSilhouette* side, FittedHead* fit) {
    std::vector<OutlineSample> outline;
    const FeaturePoint *v = rec.find("v"), *me = rec.find("me");
    if (face.params.head_outline && v && me) {
        if (!front || !side) throw std::logic_error("fit_face_head: the face's outlines need both photos' silhouettes");
        const double spacing = std::abs(v->position.y - me->position.y) / 30;
        outline = outline_samples(outline_rows(*front, face.photos.front.width), outline_rows(*side, face.photos.side.width),
                                  rec.mapping, spacing);
    }
    try {
        return fit_face_head(model, rec.points, face.params, outline, fit);
    } catch (const InputError& e) {
        throw InputError(face.path, "/photos", e.what());
    }
}

MadeFace make_face(FaceDescription description, const FaceMaking& how, FaceMakingRecord* record) {
    FaceMakingRecord local;
    FaceMakingRecord& r = record ? *record : local;
    Stopwatch stage;
    MadeFace f;
    f.description = std::move(description);
    f.reconstruction = reconstruct_points(f.description.photos, f.description.path);
    f.warnings = f.reconstruction.warnings;
    r.reconstruction_seconds = stage.lap();
    f.front_silhouette = how.front_silhouette;
    f.side_silhouette = how.side_silhouette;
    f.head = how.head;
    if (!f.head && how.head_model) {
        f.head = fit_face_head(*how.head_model, f.description, f.reconstruction, how.front_silhouette.get(),
                               how.side_silhouette.get(), &r.fit);
        r.head_fitted = true;
        f.warnings.insert(f.warnings.end(), r.fit.warnings.begin(), r.fit.warnings.end());
    }
    r.head_fit_seconds = stage.lap();
    f.input = neutral_input(f.description, f.reconstruction, f.head);
    if (how.snap_outline) {
        if (!f.front_silhouette || !f.side_silhouette) throw std::logic_error("make_face: the outline snap needs both photos' silhouettes");
        f.input.front_silhouette = f.front_silhouette.get();
        f.input.side_silhouette = f.side_silhouette.get();
        f.input.mapping = f.reconstruction.mapping;
        f.input.shows = f.description.photos.shows;
    }
    f.neutral = std::make_shared<const FaceSurface>(build_face_surface(f.input));
    f.reference = f.neutral->patches().reference;
    for (const char* nk : {"nk_f", "nk_b", "nk_l", "nk_r"}) f.neck_pivot += f.neutral->landmark_point(nk) / 4.0;
    r.surface_seconds = stage.lap();
    return f;
}

}  // namespace kao
