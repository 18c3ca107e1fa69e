// Reference figures: a reference lying a known distance outside the skin measures that distance
// over the face region, and a scan's inner sheet (behind it, its normals meeting the outer one)
// does not count.
#include "render/reference_figures.h"
#include "face/face_surface.h"
#include "scene/camera_path.h"
#include "support/synthetic_face.h"
#include "tessellate/dice.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

// The skin diced coarsely, each vertex moved `offset` along its normal, appended to `out`.
void add_sheet(const PatchNetwork& skin, double face_width, float offset, TriangleMesh& out) {
    DicingCamera cam;
    cam.world_to_camera = look_at_matrix(Vec3d(0, 0, 50 * face_width), Vec3d(0, 0, 0), 0).inverse();
    cam.focal_px = 50 * 400;
    cam.width = cam.height = 400;
    const TriangleMesh m = dice(skin, cam, DicingRate{4.0, 1.0, 256});
    const uint32_t first = uint32_t(out.positions.size());
    for (size_t v = 0; v < m.positions.size(); ++v) {
        out.positions.push_back(m.positions[v] + m.normals[v] * offset);
        out.normals.push_back(m.normals[v]);
    }
    for (uint32_t i : m.indices) out.indices.push_back(first + i);
}

TEST(ReferenceFigures, AnOffsetSkinMeasuresItsOffsetAndItsInnerSheetDoesNotCount) {
    const FaceSurface f = build_face_surface(test::synthetic_face_input());
    FacePatches fp = f.patches();
    fp.reference.resize(f.skin_patch_count());
    const PatchNetwork skin(fp.reference);
    const double width = f.face_width;
    TriangleMesh ref;
    add_sheet(skin, width, float(0.01 * width), ref);   // the outer skin, 1% of the face width out
    add_sheet(skin, width, float(-0.03 * width), ref);  // an inner sheet, 3% in
    const ReferenceFigures r = reference_figures(ref.positions, ref.normals, ref.indices, f.fine, skin, width);
    EXPECT_GT(r.points, 500u);
    EXPECT_LT(r.points, ref.positions.size() / 2);  // the face region of the outer sheet only
    EXPECT_NEAR(r.mean, 0.01, 0.001);
    EXPECT_NEAR(r.p95, 0.01, 0.002);
}

TEST(ReferenceFigures, NothingWithinAQuarterOfTheFaceWidthCountsNothing) {
    const FaceSurface f = build_face_surface(test::synthetic_face_input());
    FacePatches fp = f.patches();
    fp.reference.resize(f.skin_patch_count());
    const PatchNetwork skin(fp.reference);
    TriangleMesh ref;
    add_sheet(skin, f.face_width, float(0.3 * f.face_width), ref);
    const ReferenceFigures r = reference_figures(ref.positions, ref.normals, ref.indices, f.fine, skin, f.face_width);
    EXPECT_EQ(r.points, 0u);
    EXPECT_EQ(r.mean, 0.0);
}

}  // namespace
}  // namespace kao
