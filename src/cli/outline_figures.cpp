// Outline figures: the photos' silhouettes (reused from --snap-outline when it made them).
#include "cli/outline_figures.h"
#include "io/image_input.h"
#include "io/photo_silhouette.h"

namespace kao {

namespace {

PhotoSilhouette silhouette_of(const FacePhoto& photo, const std::shared_ptr<PhotoSilhouette>& made) {
    return made ? *made : photo_silhouette(load_image(photo.image, photo.color_space));
}

}  // namespace

OutlineFigures outline_figures(const BuiltFace& b) {
    const FacePhotos& ph = b.face.photos;
    const PhotoMapping& m = b.rec.mapping;
    return {outline_fit(b.surface, m, PhotoPlane::Front, silhouette_of(ph.front, b.front_silhouette)),
            outline_fit(b.surface, m, PhotoPlane::Side, silhouette_of(ph.side, b.side_silhouette))};
}

}  // namespace kao
