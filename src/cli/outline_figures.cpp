// Outline figures: the built face's outline against the silhouettes its build made.
#include "cli/outline_figures.h"

namespace kao {

OutlineFigures outline_figures(const BuiltFace& b) {
    const PhotoMapping& m = b.rec.mapping;
    return {outline_fit(b.surface, m, PhotoPlane::Front, *b.front_silhouette),
            outline_fit(b.surface, m, PhotoPlane::Side, *b.side_silhouette)};
}

}  // namespace kao
