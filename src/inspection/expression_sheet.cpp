// Expression sheet: one posed rebuild per expression, each rendered from the two sheets' cameras.
#include "inspection/expression_sheet.h"
#include "base/stopwatch.h"
#include "inspection/inspection_views.h"
#include "io/png_output.h"
#include <algorithm>
#include <filesystem>

namespace kao {

namespace {

// The tiles' tessellation edge on screen: twice a shot's (a tile is small, its silhouettes stay
// smooth) for a quarter of the triangles: the sheet's time is mostly dicing and tracing.
constexpr double kTileDicingPixels = 2.0;

}  // namespace

Shot face_tile_shot(const FaceInstance& face, const FaceSurface& neutral, const Vec3d& dir, const ContactSheetLayout& layout) {
    auto at = [&](const char* name) { return neutral.fit(name)->on_surface; };
    const Vec3d brow = at("g"), chin = at("me"), span = brow - chin;
    // Up and down: from a quarter of the span above the brows (a raised brow stays in) to a sixth
    // below the chin (an open jaw's stays in).
    const double frame_height = span.length() * 1.45;
    const Vec3d middle = chin + span * 0.55;
    // Across: centred between the face's outermost points as the camera sees them (from the nose
    // tip to an ear in a three-quarter view), with a margin: the side nearer the camera (the nose
    // in a three-quarter view) looks larger in perspective.
    const Vec3d across = Vec3d(0, 1, 0).cross(dir).normalized();  // the picture's left to right
    double left = 1e300, right = -1e300;
    for (const char* name : {"prn", "zy_l", "zy_r", "t_l", "t_r"}) {
        left = std::min(left, across.dot(at(name)));
        right = std::max(right, across.dot(at(name)));
    }
    // A fifth of the way from the middle toward the nose tip: the lips and an open jaw reach past
    // it in a three-quarter view (none of the way from the front, where the nose is the middle).
    const double mid = (left + right) / 2, toward_nose = 0.2 * (across.dot(at("prn")) - mid);
    const Vec3d centre = middle + across * (mid + toward_nose - across.dot(middle));
    const double frame_width =
        std::max(frame_height * layout.picture_width / layout.picture_height, (right - left) * 1.3);  // horizontal fit
    const double head = (at("v") - chin).length();  // view_shot's unit
    Shot shot = view_shot(face, neutral, centre, dir, frame_width / head);
    shot.format = Format{layout.picture_width, layout.picture_height, 1.0};
    shot.settings.dicing_rate_px = kTileDicingPixels;
    return shot;
}

ExpressionSheetTimes write_expression_sheets(const std::string& dir, const FaceInstance& face,
                                             const FaceBuildInput& neutral_input, const FaceSurface& neutral,
                                             const std::vector<SheetExpression>& expressions, double weight,
                                             DecodedPhotos& photos, const ContactSheetLayout& layout) {
    namespace fs = std::filesystem;
    struct SheetView {
        const char* file;
        Shot shot;
        ContactSheet sheet;
    };
    ExpressionSheetTimes times;
    times.tiles = expressions.size() + 1;
    SheetView views[] = {{"contact-sheet.png", face_tile_shot(face, neutral, Vec3d(0, 0, 1), layout), {times.tiles, layout}},
                         {"contact-sheet-three-quarter.png", face_tile_shot(face, neutral, kThreeQuarterView, layout),
                          {times.tiles, layout}}};
    auto place = [&](size_t index, const FaceSurface& s, const std::string& label) {
        const Stopwatch clock;
        for (SheetView& v : views) v.sheet.place(index, render_face_view(v.shot, face, s, SkinShading::Photo, photos), label);
        times.render_seconds += clock.seconds();
    };
    place(0, neutral, kNeutralTileLabel);
    for (size_t k = 0; k < expressions.size(); ++k) {
        const Stopwatch clock;
        const FaceSurface posed = build_face_surface(posed_input(neutral_input, neutral, {{expressions[k].expression, weight}}));
        times.build_seconds += clock.seconds();
        place(k + 1, posed, expressions[k].label);
    }
    fs::create_directories(dir);
    for (const SheetView& v : views) write_png((fs::path(dir) / v.file).string(), v.sheet.image());
    return times;
}

}  // namespace kao
