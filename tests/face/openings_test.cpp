// Openings [S3.4]: the eyes and the mouth are open seams joined at their corners; the corners'
// borders are G1 (OpeningCorners tests), everything else stays C2; posing a lid moves its margin and nothing outside its own region; the lids rest on
// the eyeball.
#include "face/face_layout.h"
#include "face/face_surface.h"
#include "face/grid_openings.h"
#include "face/opening_corners.h"
#include "face/seam_borders.h"
#include "support/synthetic_face.h"
#include "surface/continuity.h"
#include "surface/patch_network.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

size_t skin_count(const FaceSurface& f) { return size_t(f.fine.u().spans()) * size_t(f.fine.w().spans()); }

std::vector<BiquarticPatch> skin_patches(const FaceSurface& f) {
    std::vector<BiquarticPatch> p = f.patches().patches;
    p.resize(skin_count(f));
    return p;
}

TEST(Openings, SeamsOpenTheCornersJoinG1EverythingElseC2AndTheHeadIsClosed) {
    const FaceSurface f = build_face_surface(test::opened_synthetic_face_input());
    const PatchNetwork net(skin_patches(f));
    int open = 0, collapsed = 0;
    for (const Border& b : net.borders()) {
        open += !b.shared && !b.collapsed;
        collapsed += b.collapsed;
    }
    EXPECT_EQ(collapsed, f.fine.u().spans());  // the crown
    const int seams = seam_borders(f, net).seams;
    EXPECT_GE(seams, 6);                       // two eyes and a mouth, each a few spans long
    // Open: the neck's end, and both sides of every seam span.
    EXPECT_EQ(open, f.fine.u().spans() + 2 * seams);
    const ContinuityMeasure c = measure_continuity(net, f.face_width, g1_corner_edges(f.openings, f.fine));
    EXPECT_EQ(c.g1_borders, 12);  // OpeningCorners tests
    EXPECT_LE(c.max_g1_tangent_gap, 1e-6);
    EXPECT_LE(c.max_position_gap, 1e-9 * f.face_width);
    // The sampled curvature jump of a C2 build is ~1e-5 (second differences on spans a thousandth
    // of the face wide); a broken C2 join measures 1e-2 and more (SplineSurface tests).
    EXPECT_LE(c.max_curvature_gap, 1e-4);
    EXPECT_LE(c.max_tangent_gap, 1e-6);
}

TEST(Openings, TheSeamsCornersAreOneVertexOnBothSides) {
    const FaceSurface f = build_face_surface(test::opened_synthetic_face_input());
    const PatchNetwork net(skin_patches(f));
    const int su = f.fine.u().spans();
    int corners = 0;
    for (int kw = 1; kw < f.fine.w().spans(); ++kw)
        for (int ku = 0; ku < su; ++ku) {
            if (!is_seam_border(f.openings, f.fine, ku, kw)) continue;
            const uint32_t lower = uint32_t(ku + su * kw), upper = uint32_t(ku + su * (kw - 1));
            if (!is_seam_border(f.openings, f.fine, (ku + su - 1) % su, kw)) {  // the seam's first span
                EXPECT_EQ(net.corner_of(lower, 0), net.corner_of(upper, 3));
                ++corners;
            }
            if (!is_seam_border(f.openings, f.fine, (ku + 1) % su, kw)) {  // its last
                EXPECT_EQ(net.corner_of(lower, 1), net.corner_of(upper, 2));
                ++corners;
            } else {  // inside the seam the two margins have parted
                EXPECT_NE(net.corner_of(lower, 1), net.corner_of(upper, 2));
            }
        }
    EXPECT_EQ(corners, 6);  // two per opening
}

TEST(Openings, OpeningTheLidsLiftsTheUpperMarginAndLowersTheLowerOne) {
    const FaceSurface closed = build_face_surface(test::synthetic_face_input());
    const FaceSurface open = build_face_surface(test::opened_synthetic_face_input());
    for (const std::string side : {"l", "r"}) {
        const double up = open.landmark_point("ps_" + side).y - closed.landmark_point("ps_" + side).y;
        const double down = open.landmark_point("pi_" + side).y - closed.landmark_point("pi_" + side).y;
        EXPECT_GT(up, 0.1 * open.eyes[0].radius) << side;
        EXPECT_LT(down, 0.0) << side;
        EXPECT_GT(up, -2 * down) << side;  // 20 degrees up against 5 down
    }
    // The lip part lowers the lower lip's margin at the stomion, not the upper one's.
    const Vec2d sto = face_layout().node.at("sto");
    EXPECT_LT(open.evaluate(sto.x, sto.y, true).y, closed.evaluate(sto.x, sto.y, true).y - 1e-4);
    EXPECT_NEAR(open.evaluate(sto.x, sto.y, false).y, closed.evaluate(sto.x, sto.y, false).y, 1e-3);
}

TEST(Openings, AnOpeningsPoseChangesOnlyItsOwnRegion) {
    FaceBuildInput in = test::synthetic_face_input();
    const FaceSurface base = build_face_surface(in);
    in.params.mouth.lips_part_deg = 10;
    const FaceSurface parted = build_face_surface(in);
    const std::vector<BiquarticPatch> a = skin_patches(base), b = skin_patches(parted);
    const auto& bw = base.fine.w().breaks();
    const double mouth_top = face_layout().node.at("sn").y;
    int changed = 0;
    for (size_t k = 0; k < a.size(); ++k) {
        const int kw = int(k) / base.fine.u().spans();
        if (bw[size_t(kw + 1)] <= mouth_top) {  // the eyes and above
            EXPECT_EQ(a[k].net(), b[k].net()) << "patch " << k;
        }
        changed += a[k].net() != b[k].net();
    }
    EXPECT_GT(changed, 0);
}

TEST(Openings, LidsRestOnTheEyeballAndTheFeaturePointsStayOnThePhotographedSkin) {
    const FaceSurface f = build_face_surface(test::opened_synthetic_face_input());
    EXPECT_EQ(f.eye_interference_samples, 0);
    for (const FeatureFit& fit : f.fits) EXPECT_LE(fit.residual, 1e-9 * f.face_width) << fit.name;
}

TEST(Openings, TheReferenceSkinIsThePhotographedOne) {
    const FaceSurface f = build_face_surface(test::opened_synthetic_face_input());
    const FacePatches p = f.patches();
    ASSERT_EQ(p.patches.size(), p.reference.size());
    // The reference (Pref) of the skin is the skin before posing: the photographed seam points lie
    // on it, and the posed lid differs from it.
    const Vec2d ps = face_layout().node.at("ps_l");
    EXPECT_NEAR((f.evaluate_photographed(ps.x, ps.y) - f.fit("ps_l")->target).length(), 0.0, 1e-9);
    int differ = 0;
    for (size_t k = 0; k < skin_count(f); ++k) differ += p.patches[k].net() != p.reference[k].net();
    EXPECT_GT(differ, 0);
}


// A build's opening regions are those of the grid it is built on: a second grid gets its own
// control points, not the first one's (the build once kept the first grid's regions for every
// later grid), and asking again for a grid gives the same regions at the same address (the
// built faces' sides point at them).
TEST(Openings, RegionsAreThoseOfTheGridAskedFor) {
    const FaceLayout& l = face_layout();
    const SplineSurface layout_grid(QuarticSpline(l.fine_u, true), QuarticSpline(l.fine_w, false));
    // One more knot at the back of the head (u near 0, before every opening) and one at the
    // crown: every opening's control points move to other indices.
    std::vector<double> u = l.fine_u, w = l.fine_w;
    u.insert(u.begin() + 1, 0.5 * (u[0] + u[1]));
    w.insert(w.begin() + 1, 0.5 * (w[0] + w[1]));
    const SplineSurface finer(QuarticSpline(u, true), QuarticSpline(w, false));
    const std::vector<OpeningRegion>* first = &grid_opening_regions(layout_grid);
    for (const SplineSurface* grid : {&layout_grid, &finer, &layout_grid, &finer}) {
        const std::vector<OpeningRegion> expected = opening_regions(*grid);
        const std::vector<OpeningRegion>& got = grid_opening_regions(*grid);
        ASSERT_EQ(got.size(), 3u);
        for (size_t k = 0; k < got.size(); ++k) {
            EXPECT_EQ(got[k].name, expected[k].name);
            EXPECT_EQ(got[k].i, expected[k].i);
            EXPECT_EQ(got[k].j, expected[k].j);
            EXPECT_EQ(got[k].seam_i, expected[k].seam_i);
        }
        EXPECT_EQ(&got == first, grid == &layout_grid);
    }
    // The two grids' regions do differ, so the loop above tells one from the other.
    const std::vector<OpeningRegion> a = opening_regions(layout_grid), b = opening_regions(finer);
    for (size_t k = 0; k < a.size(); ++k) {
        EXPECT_NE(a[k].i, b[k].i);
        EXPECT_NE(a[k].j, b[k].j);
    }
}

}  // namespace
}  // namespace kao
