// Seam borders [S3.4]: an opened face's seams are found on its openings and left open by the
// skin's network; the closed spline's own network joins the same seams.
#include "face/seam_borders.h"
#include "support/synthetic_face.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

TEST(SeamBorders, TheOpenedSkinLeavesItsSeamsOpenTheClosedSplineJoinsThem) {
    const FaceSurface f = build_face_surface(test::opened_synthetic_face_input());
    std::vector<BiquarticPatch> skin = f.patches().patches;
    skin.resize(f.skin_patch_count());
    const SeamBorders opened = seam_borders(f, PatchNetwork(skin));
    EXPECT_GE(opened.seams, 6);  // two eyes and a mouth, each a few spans long
    EXPECT_EQ(opened.open, opened.seams);  // lids and lips parted: no seam's sides coincide
    // The spline closed across the openings: the same seams, every one of them joined.
    const SeamBorders closed = seam_borders(f, PatchNetwork(f.fine.patches()));
    EXPECT_EQ(closed.seams, opened.seams);
    EXPECT_EQ(closed.open, 0);
}

}  // namespace
}  // namespace kao
