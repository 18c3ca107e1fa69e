// The openings' corners [S3.4]: the borders between each corner's patch and the first margin
// patch either side of the seam are G1 (tangent planes continuous, curvature free), every other
// border stays C2; open margins leave a corner at an angle, closed ones do not turn.
#include "face/face_layout.h"
#include "face/face_surface.h"
#include "face/opening_corners.h"
#include "support/synthetic_face.h"
#include "surface/continuity.h"
#include "surface/patch_network.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

std::vector<BiquarticPatch> skin_patches(const FaceSurface& f) {
    std::vector<BiquarticPatch> p = f.patches().patches;
    p.resize(size_t(f.fine.u().spans()) * size_t(f.fine.w().spans()));
    return p;
}

// The G1 edges come in pairs: the upper margin patch's, then the lower's, at one corner.
// Columns at the corner and next to it.
int corner_column(const EdgeRef& e) { return e.edge == PatchEdge::U0 ? 0 : 4; }
int next_column(const EdgeRef& e) { return e.edge == PatchEdge::U0 ? 1 : 3; }

TEST(OpeningCorners, TheCornersBordersAreG1AndEveryOtherBorderStaysC2) {
    const FaceSurface f = build_face_surface(test::opened_synthetic_face_input());
    const PatchNetwork net(skin_patches(f));
    const std::vector<EdgeRef> g1 = g1_corner_edges(f.openings, f.fine);
    ASSERT_EQ(g1.size(), 12u);  // two eyes and a mouth, two corners each, above and below the seam
    for (const EdgeRef& e : g1) EXPECT_TRUE(net.borders()[net.border_of(e.patch, e.edge)].shared) << e.patch;
    const ContinuityMeasure m = measure_continuity(net, f.face_width, g1);
    EXPECT_EQ(m.g1_borders, 12);
    EXPECT_LE(m.max_g1_tangent_gap, 1e-6);
    EXPECT_LE(m.max_position_gap, 1e-9 * f.face_width);
    EXPECT_LE(m.max_curvature_gap, 1e-4);  // the C2 ones (Openings tests: a broken C2 join is 1e-2)
    EXPECT_LE(m.max_tangent_gap, 1e-6);
    // The G1 borders are not C2: measured as C2, their curvature jumps.
    EXPECT_GT(measure_continuity(net, f.face_width).max_curvature_gap, 1e-2);
}

TEST(OpeningCorners, OpenMarginsLeaveEachCornerAtAnAngle) {
    const FaceSurface f = build_face_surface(test::opened_synthetic_face_input());
    const std::vector<BiquarticPatch> p = skin_patches(f);
    const std::vector<EdgeRef> g1 = g1_corner_edges(f.openings, f.fine);
    for (size_t k = 0; k < g1.size(); k += 2) {
        const BiquarticPatch &up = p[g1[k].patch], &lo = p[g1[k + 1].patch];
        const int c0 = corner_column(g1[k]), c1 = next_column(g1[k]);
        ASSERT_EQ(up.cp(c0, 4), lo.cp(c0, 0));  // the corner is one point
        // With C2 borders the two margins leave the corner along one tangent; now each turns
        // toward its own side.
        const Vec3d a = (up.cp(c1, 4) - up.cp(c0, 4)).normalized(), b = (lo.cp(c1, 0) - lo.cp(c0, 0)).normalized();
        EXPECT_GT(std::acos(std::clamp(a.dot(b), -1.0, 1.0)), 2.0 * kPi / 180) << "corner " << k / 2;
        // The upper margin turns up (toward the crown, against the corner line's w), the lower down.
        const Vec3d line = lo.cp(c0, 1) - up.cp(c0, 3);
        EXPECT_LT((a - b).dot(line), 0.0) << "corner " << k / 2;
    }
}

TEST(OpeningCorners, EachCornersLineIsStraightBesideTheSeam) {
    const FaceSurface f = build_face_surface(test::opened_synthetic_face_input());
    const std::vector<BiquarticPatch> p = skin_patches(f);
    const std::vector<EdgeRef> g1 = g1_corner_edges(f.openings, f.fine);
    for (size_t k = 0; k < g1.size(); k += 2) {
        const BiquarticPatch &up = p[g1[k].patch], &lo = p[g1[k + 1].patch];
        const int c0 = corner_column(g1[k]);
        const Vec3d corner = up.cp(c0, 4), t = (lo.cp(c0, 4) - up.cp(c0, 0)).normalized();
        for (int j = 0; j < 5; ++j)
            for (const Vec3d& q : {up.cp(c0, j), lo.cp(c0, j)}) {
                const Vec3d d = q - corner;
                EXPECT_LE((d - t * d.dot(t)).length(), 1e-9 * f.face_width) << "corner " << k / 2 << " row " << j;
            }
    }
}

TEST(OpeningCorners, TheSkinEvaluatesAsItsPatchesOnTheTurnedMargins) {
    const FaceSurface f = build_face_surface(test::opened_synthetic_face_input());
    const std::vector<BiquarticPatch> p = skin_patches(f);
    const std::vector<double>&bu = f.fine.u().breaks(), &bw = f.fine.w().breaks();
    const int su = f.fine.u().spans();
    for (const EdgeRef& e : g1_corner_edges(f.openings, f.fine)) {
        const int ku = int(e.patch) % su, kw = int(e.patch) / su;
        for (double s : {0.3, 0.7}) {
            const double u = bu[size_t(ku)] + s * (bu[size_t(ku + 1)] - bu[size_t(ku)]);
            const double w = bw[size_t(kw)] + (1 - s) * (bw[size_t(kw + 1)] - bw[size_t(kw)]);
            EXPECT_LE((f.evaluate(u, w) - p[e.patch].evaluate(s, 1 - s)).length(), 1e-12 * f.face_width) << e.patch;
        }
    }
}

TEST(OpeningCorners, ClosedLipsDoNotTurnAndTheirSeamStaysJoined) {
    const FaceSurface f = build_face_surface(test::synthetic_face_input());  // lips not parted
    const OpeningSides& mouth = f.openings[2];
    ASSERT_EQ(mouth.region->kind, OpeningKind::Mouth);
    ASSERT_EQ(mouth.turns.size(), 4u);
    for (const CornerTurn& t : mouth.turns) EXPECT_EQ(t.delta, Vec3d(0.0));
    const PatchNetwork net(skin_patches(f));
    const int su = f.fine.u().spans();
    int seams = 0;
    for (int kw = 1; kw < f.fine.w().spans(); ++kw)
        for (int ku = 0; ku < su; ++ku)
            if (is_seam_border(f.openings, f.fine, ku, kw) && std::abs(f.fine.w().breaks()[size_t(kw)] - mouth.region->seam_w) < 1e-12) {
                ++seams;
                EXPECT_TRUE(net.borders()[net.border_of(uint32_t(ku + su * kw), PatchEdge::W0)].shared) << ku;
            }
    EXPECT_GT(seams, 2);
}

}  // namespace
}  // namespace kao
