// Outline figures: the built face's outline against the silhouettes its build made.
#include "cli/outline_figures.h"

namespace kao {

OutlineFigures outline_figures(const BuiltFace& b, DecodedPhotos& photos) {
    const PhotoMapping& m = b.face().reconstruction.mapping;
    const FacePhotos& ph = b.face().description.photos;
    return {outline_fit(b.surface(), m, PhotoPlane::Front, *photos.silhouette(ph.front)),
            outline_fit(b.surface(), m, PhotoPlane::Side, *photos.silhouette(ph.side))};
}

}  // namespace kao
