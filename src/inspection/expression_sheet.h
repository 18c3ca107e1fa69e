// The expression contact sheet (kao expression sheet FACE.json EXPRESSIONS... --inspect DIR): what
// each expression of a library does to one face, on one picture beside its neutral [issue 13].
// The face posed by each expression alone (at one weight), rendered as the posed renders are
// (inspection_views' render_face_view: the photos as they are) at tile size, cropped to the face
// by one camera that frames the neutral face (so a tile differs from the first only where the
// expression moves the face), its name under it; the neutral face is the first tile.
// contact-sheet.png looks from the front, contact-sheet-three-quarter.png from the model renders'
// three-quarter view.
#pragma once
#include "expression/expression.h"
#include "face/face_surface.h"
#include "inspection/contact_sheet.h"
#include "io/decoded_photos.h"
#include "scene/shot.h"
#include <string>
#include <vector>

namespace kao {

// The sheet's first tile's name: the neutral build itself, no expression applied.
constexpr const char* kNeutralTileLabel = "no expression";

struct SheetExpression {
    std::string label;  // written under the tile
    const Expression* expression = nullptr;
};

struct ExpressionSheetTimes {
    size_t tiles = 0;            // per sheet, the neutral's included
    double build_seconds = 0;    // the posed rebuilds
    double render_seconds = 0;   // both sheets' tiles
};

// The sheet's camera: the neutral face from above the brows (g) to below the chin (me), filling
// the layout's picture, seen from `dir`.
Shot face_tile_shot(const FaceInstance& face, const FaceSurface& neutral, const Vec3d& dir, const ContactSheetLayout& layout);

// Writes DIR/contact-sheet.png and DIR/contact-sheet-three-quarter.png: the neutral face built as
// `neutral` from `neutral_input`, then each expression at `weight`, in order.
ExpressionSheetTimes write_expression_sheets(const std::string& dir, const FaceInstance& face,
                                             const FaceBuildInput& neutral_input, const FaceSurface& neutral,
                                             const std::vector<SheetExpression>& expressions, double weight,
                                             DecodedPhotos& photos, const ContactSheetLayout& layout = {});

}  // namespace kao
