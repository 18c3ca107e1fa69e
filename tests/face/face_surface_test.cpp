// The face surface build [S3.1-S3.2]: through every feature point, C2, local (moving the chin
// leaves the forehead bit-identical, moving an eye corner leaves the chin bit-identical), and
// fixing points kept by their own control points; the skin's patches and the patch count without
// assembling them all.
#include "face/face_layout.h"
#include "face/face_surface.h"
#include "face/landmarks.h"
#include "support/synthetic_face.h"
#include "surface/continuity.h"
#include "surface/patch_network.h"
#include <gtest/gtest.h>
#include <cmath>
#include <set>
#include <tuple>

namespace kao {
namespace {

using test::photos_of;
using test::synthetic_landmarks;

FaceSurface build(const FacePhotos& photos) {
    const PhotoReconstruction r = reconstruct_points(photos, "face.json");
    return build_face_surface(FaceBuildInput(r.points));
}

TEST(FaceLayout, EveryLandmarkHasItsOwnKnotNode) {
    const FaceLayout& l = face_layout();
    std::set<std::tuple<double, double, int>> nodes;
    for (const auto& [name, uw] : l.node) {
        // The lid points ps and pi share a node on the eye's seam, one on each side of it [S3.4].
        SeamLandmark seam{OpeningKind::Mouth, SeamSide::Both};
        const int side = seam_landmark(name, seam) ? int(seam.side) : -1;
        EXPECT_TRUE(nodes.insert({std::fmod(uw.x, 1.0), uw.y, side}).second) << name << " shares a node";
        if (name == "v") continue;
        EXPECT_TRUE(std::count(l.fine_u.begin(), l.fine_u.end(), std::fmod(uw.x, 1.0))) << name;
        EXPECT_TRUE(std::count(l.fine_w.begin(), l.fine_w.end(), uw.y)) << name;
    }
    for (double c : l.coarse_u) EXPECT_TRUE(std::count(l.fine_u.begin(), l.fine_u.end(), c)) << c;
    for (double c : l.coarse_w) EXPECT_TRUE(std::count(l.fine_w.begin(), l.fine_w.end(), c)) << c;
}

TEST(FaceSurface, PassesThroughEveryFeaturePoint) {
    const FaceSurface f = build(photos_of(synthetic_landmarks()));
    EXPECT_GT(f.face_width, 0.05);
    double worst = 0;
    for (const FeatureFit& fit : f.fits) worst = std::max(worst, fit.residual / f.face_width);
    EXPECT_LE(worst, 1e-9);
    EXPECT_EQ(f.fits.size(), landmark_table().size());
}

TEST(FaceSurface, SkinPatchesAndPatchCountAreThoseOfPatches) {
    // The shortcuts the shader binding and kao edit take: the same patches, one assembly fewer.
    const FaceSurface f = build(photos_of(synthetic_landmarks()));
    const FacePatches all = f.patches();
    EXPECT_EQ(f.patch_count(), all.patches.size());
    EXPECT_EQ(f.patch_count(), f.patches(false).patches.size());
    const std::vector<BiquarticPatch> posed = f.skin_patches(), photographed = f.skin_patches(true);
    ASSERT_EQ(posed.size(), f.skin_patch_count());
    ASSERT_EQ(photographed.size(), f.skin_patch_count());
    for (size_t p = 0; p < posed.size(); ++p) {
        EXPECT_EQ(posed[p].net(), all.patches[p].net()) << p;
        EXPECT_EQ(photographed[p].net(), all.reference[p].net()) << p;
    }
}

// The locality of S3 is the build's: one feature point moved in 3D, all others as they were. (The
// S4.3 fit of the photos' heights is global by nature: a point moved on one photo may shift a.)
std::vector<BiquarticPatch> patches_after_moving(const std::string& name, const Vec3d& by) {
    FaceBuildInput in(reconstruct_points(photos_of(synthetic_landmarks()), "face.json").points);
    for (FeaturePoint& p : in.points)
        if (p.name == name) p.position += by;
    return build_face_surface(in).patches().patches;
}

// Patches whose w range lies inside [w0, w1].
std::vector<size_t> patches_between(const SplineSurface& s, double w0, double w1) {
    std::vector<size_t> out;
    const auto& bw = s.w().breaks();
    for (int kw = 0; kw < s.w().spans(); ++kw)
        if (bw[size_t(kw)] >= w0 && bw[size_t(kw + 1)] <= w1)
            for (int ku = 0; ku < s.u().spans(); ++ku) out.push_back(size_t(ku + s.u().spans() * kw));
    return out;
}

TEST(FaceSurface, MovingTheChinLeavesTheForeheadBitIdentical) {
    const FaceSurface base = build(photos_of(synthetic_landmarks()));
    const auto before = base.patches().patches;
    const auto after = patches_after_moving("gn", Vec3d(0.003, -0.004, 0.006));
    size_t changed = 0;
    for (size_t k = 0; k < before.size(); ++k) changed += before[k].net() != after[k].net();
    EXPECT_GT(changed, 0u);
    // The forehead: everything above the brows (g, sci).
    for (size_t k : patches_between(base.fine, 0.0, face_layout().node.at("g").y)) EXPECT_EQ(before[k].net(), after[k].net()) << "patch " << k;
}

TEST(FaceSurface, MovingAnEyeCornerLeavesTheChinBitIdentical) {
    const FaceSurface base = build(photos_of(synthetic_landmarks()));
    const auto before = base.patches().patches;
    const auto after = patches_after_moving("ex_l", Vec3d(-0.002, 0.0015, -0.003));
    size_t changed = 0;
    for (size_t k = 0; k < before.size(); ++k) changed += before[k].net() != after[k].net();
    EXPECT_GT(changed, 0u);
    // The chin: everything below the gnathion.
    for (size_t k : patches_between(base.fine, face_layout().node.at("gn").y, 1.0)) EXPECT_EQ(before[k].net(), after[k].net()) << "patch " << k;
}

TEST(FaceSurface, AFixingPointIsNotMovedByItsNeighbours) {
    // Moving the nose wing (al) must not move the nose tip (prn, a fixing point [S2.5]).
    FaceBuildInput in(reconstruct_points(photos_of(synthetic_landmarks()), "face.json").points);
    const FaceSurface base = build_face_surface(in);
    for (FeaturePoint& p : in.points)
        if (p.name == "al_l") p.position += Vec3d(0.004, -0.0025, 0.002);
    const FaceSurface moved = build_face_surface(in);
    EXPECT_LT((base.fit("prn")->on_surface - moved.fit("prn")->on_surface).length(), 1e-12 * base.face_width);
    EXPECT_NE(base.fit("al_l")->on_surface, moved.fit("al_l")->on_surface);
}

}  // namespace
}  // namespace kao

namespace kao {
namespace {

TEST(Eyes, PlacedFromTheCornersBehindTheSkinWithNoInterference) {
    const FaceSurface f = build(photos_of(synthetic_landmarks()));
    for (const Eyeball& e : f.eyes) {
        const Vec3d en = f.fit("en_" + e.side)->on_surface, ex = f.fit("ex_" + e.side)->on_surface;
        EXPECT_NEAR(e.radius, 0.42 * (ex - en).length(), 1e-12);
        EXPECT_LT(e.center.z, 0.5 * (en.z + ex.z));  // behind the corners
        EXPECT_EQ(e.interference_samples, 0);
        EXPECT_EQ(eye_interference([&](double u, double w) { return f.evaluate(u, w); }, e, 0.0), 0);
        // Left eye on the subject's left (+X).
        EXPECT_EQ(e.center.x > 0, e.side == "l");
    }
    // An eyeball pushed forward into the skin is interference.
    Eyeball forward = f.eyes[0];
    forward.center.z += 2 * forward.radius;
    EXPECT_GT(eye_interference([&](double u, double w) { return f.evaluate(u, w); }, forward, 0.0), 0);
}

}  // namespace
}  // namespace kao
