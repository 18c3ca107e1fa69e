// Reference figures: a reference lying a known distance outside the skin measures that distance
// over the face region, a scan's inner sheet (behind it, its normals meeting the outer one)
// hardly counts, and a reference farther than a quarter of the face width is not measured.
#include "render/reference_figures.h"
#include "face/face_surface.h"
#include "scene/camera_path.h"
#include "support/synthetic_face.h"
#include "tessellate/dice.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

// The skin diced, each vertex moved `offset` along its normal and then by `shift`, appended to
// `out`.
void add_sheet(const PatchNetwork& skin, double face_width, float offset, TriangleMesh& out,
               const Vec3f& shift = Vec3f(0.0f)) {
    DicingCamera cam;
    cam.world_to_camera = look_at_matrix(Vec3d(0, 0, 50 * face_width), Vec3d(0, 0, 0), 0).inverse();
    cam.focal_px = 50 * 400;
    cam.width = cam.height = 400;
    const TriangleMesh m = dice(skin, cam, DicingRate{2.0, 1.0, 256});
    const uint32_t first = uint32_t(out.positions.size());
    for (size_t v = 0; v < m.positions.size(); ++v) {
        out.positions.push_back(m.positions[v] + m.normals[v] * offset + shift);
        out.normals.push_back(m.normals[v]);
    }
    for (uint32_t i : m.indices) out.indices.push_back(first + i);
}

struct Skin {
    FaceSurface face;
    std::vector<BiquarticPatch> photographed;  // the skin patches as photographed
};

Skin synthetic_skin() {
    Skin s{build_face_surface(test::synthetic_face_input()), {}};
    s.photographed = s.face.patches().reference;
    s.photographed.resize(s.face.skin_patch_count());
    return s;
}

ReferenceFigures figures(const Skin& s, const TriangleMesh& ref) {
    return reference_figures(ref.positions, ref.normals, ref.indices, s.face.fine, PatchNetwork(s.photographed),
                             s.face.face_width);
}

TEST(ReferenceFigures, AnOffsetSkinMeasuresItsOffsetAndAnInnerSheetHardlyCounts) {
    const Skin s = synthetic_skin();
    const PatchNetwork skin(s.photographed);
    const double width = s.face.face_width;
    TriangleMesh outer;
    add_sheet(skin, width, float(0.01 * width), outer);  // the outer skin, 1% of the face width out
    const ReferenceFigures one = figures(s, outer);
    EXPECT_GT(one.points, 500u);
    EXPECT_LT(one.points, outer.positions.size() / 2);  // the face region only
    EXPECT_NEAR(one.mean, 0.01, 5e-4);
    EXPECT_NEAR(one.p95, 0.01, 1e-3);
    // With an inner sheet 3% in (a scan's pockets): its points' normals meet the outer sheet, so
    // they are no outer skin; only the few that see out through the photographed openings count.
    // Counted, they would take the mean to about 0.02.
    TriangleMesh two = outer;
    add_sheet(skin, width, float(-0.03 * width), two);
    const ReferenceFigures both = figures(s, two);
    EXPECT_GE(both.points, one.points);
    EXPECT_LT(both.points, one.points + one.points / 10);
    EXPECT_LT(both.mean, 0.0125);
}

TEST(ReferenceFigures, AReferenceFartherThanAQuarterOfTheFaceWidthIsNotMeasured) {
    const Skin s = synthetic_skin();
    TriangleMesh ref;
    add_sheet(PatchNetwork(s.photographed), s.face.face_width, 0.0f, ref, Vec3f(0, 0, float(2 * s.face.face_width)));
    const ReferenceFigures r = figures(s, ref);
    EXPECT_EQ(r.points, 0u);
    EXPECT_EQ(r.mean, 0.0);
    EXPECT_EQ(r.p95, 0.0);
}

}  // namespace
}  // namespace kao
