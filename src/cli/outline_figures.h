// The report's outline figures (README: kao build): front_outline_p95 and side_outline_p95, the
// built surface's outline against each photo's silhouette (face/outline_distance), from the photos
// the face file names. Meaningful on plain backgrounds (tools/photograph's photos, studio shots).
#pragma once
#include "cli/built_face.h"
#include "face/outline_distance.h"

namespace kao {

struct OutlineFigures {
    OutlineFit front, side;
};

OutlineFigures outline_figures(const BuiltFace& b, DecodedPhotos& photos);

}  // namespace kao
