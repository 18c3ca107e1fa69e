// Outline distance (the report's front_outline_p95, side_outline_p95) on the synthetic head: its
// photos' silhouettes made by projecting dense samples of the built skin itself (independent of
// the contour code), so the surface's outline lies on them; then moved by known amounts, and an
// "ear" added where the front figure must not see it.
#include "face/outline_distance.h"
#include "support/synthetic_face.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>

namespace kao {
namespace {

const double kPixel = 0.0005;  // the synthetic photos' units per pixel (support/synthetic_face)

struct Synthetic {
    PhotoReconstruction rec;
    FaceSurface surface;
};

const Synthetic& synthetic() {
    static const Synthetic s = [] {
        Synthetic out;
        out.rec = reconstruct_points(test::photos_of(test::synthetic_landmarks()), "face.json");
        out.surface = build_face_surface(FaceBuildInput(out.rec.points));
        return out;
    }();
    return s;
}

// Per photo row, the extremes of the skin's sample points within a quarter pixel of the row's
// centre: the silhouette as a photo of the built skin shows it (fractional pixels).
PhotoSilhouette sampled_silhouette(const FaceSurface& s, const PhotoMapping& m, PhotoPlane plane) {
    PhotoSilhouette sil;
    sil.first.assign(1000, -1.0);
    sil.last.assign(1000, -1.0);
    std::vector<double> lo(1000, INFINITY), hi(1000, -INFINITY);
    FacePatches p = s.patches();
    p.reference.resize(s.skin_patch_count());
    constexpr int n = 64;
    for (const BiquarticPatch& patch : p.reference)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) {
                const Vec3d q = patch.evaluate(double(i) / n, double(j) / n);
                const Vec2d px = plane == PhotoPlane::Front ? m.front_pixel(q) : m.side_pixel(q);
                const int r = int(std::floor(px.y));
                if (r < 0 || r >= 1000 || std::abs(px.y - (r + 0.5)) > 0.25) continue;
                lo[size_t(r)] = std::min(lo[size_t(r)], px.x);
                hi[size_t(r)] = std::max(hi[size_t(r)], px.x);
            }
    for (size_t r = 0; r < 1000; ++r)
        if (lo[r] <= hi[r]) sil.first[r] = lo[r], sil.last[r] = hi[r] - 1.0;  // last + 1 is the right edge
    return sil;
}

double pixels_of_width(double fraction) { return fraction * synthetic().surface.face_width / kPixel; }

TEST(OutlineDistance, TheSurfacesOwnSilhouetteIsWithinAPixel) {
    const Synthetic& s = synthetic();
    for (PhotoPlane plane : {PhotoPlane::Front, PhotoPlane::Side}) {
        const OutlineFit f = outline_fit(s.surface, s.rec.mapping, plane, sampled_silhouette(s.surface, s.rec.mapping, plane));
        EXPECT_GT(f.samples, 200u);  // both edges of over a hundred rows
        EXPECT_LT(pixels_of_width(f.p95), 0.5) << int(plane);
    }
}

TEST(OutlineDistance, AWiderSilhouetteIsMeasuredByHowMuchWider) {
    const Synthetic& s = synthetic();
    for (PhotoPlane plane : {PhotoPlane::Front, PhotoPlane::Side}) {
        PhotoSilhouette sil = sampled_silhouette(s.surface, s.rec.mapping, plane);
        for (size_t r = 0; r < sil.first.size(); ++r)
            if (sil.first[r] >= 0) sil.first[r] -= 6, sil.last[r] += 6;
        const OutlineFit f = outline_fit(s.surface, s.rec.mapping, plane, sil);
        // 6 px sideways is at most 6 px from the outline, nearly 6 where it runs up and down.
        EXPECT_GT(pixels_of_width(f.p95), 5.0) << int(plane);
        EXPECT_LT(pixels_of_width(f.p95), 6.2) << int(plane);
    }
}

// Rows whose height (front photo) lies between lo and hi.
std::vector<size_t> rows_between(const PhotoMapping& m, double lo, double hi) {
    std::vector<size_t> rows;
    for (size_t r = 0; r < 1000; ++r) {
        const double y = (m.front_cy - (double(r) + 0.5)) * m.front_scale;
        if (y >= lo && y <= hi) rows.push_back(r);
    }
    return rows;
}

TEST(OutlineDistance, TheFrontFigureLeavesTheEarsOutButNotTheJaw) {
    const Synthetic& s = synthetic();
    const PhotoMapping& m = s.rec.mapping;
    const PhotoSilhouette exact = sampled_silhouette(s.surface, m, PhotoPlane::Front);
    const double w = s.surface.face_width, tragion = s.surface.fit("t_l")->target.y, chin = s.surface.fit("me")->target.y;
    const double base = outline_fit(s.surface, m, PhotoPlane::Front, exact).p95;
    auto with_bump = [&](double lo, double hi) {
        PhotoSilhouette sil = exact;
        for (size_t r : rows_between(m, lo, hi)) sil.last[r] += 40;  // on the subject's left
        return outline_fit(s.surface, m, PhotoPlane::Front, sil).p95;
    };
    EXPECT_EQ(with_bump(tragion - 0.25 * w, tragion + 0.2 * w), base);  // an ear
    EXPECT_GT(pixels_of_width(with_bump(chin, tragion - 0.35 * w)), 20.0);  // a jaw 40 px too wide
}

TEST(OutlineDistance, OuterOutlineKeepsOnlyTheOutermostCrossings) {
    // Two vertical contour lines at x = -1 and x = 1 and an inner one at x = 0.2 (a nose's side):
    // the outer outline is the two outer lines and the top join; a point at x = 0.3 is 0.7 from it.
    const std::vector<SilhouetteSegment> lines = {{Vec3d(-1, 0, 0), Vec3d(-1, 2, 0)},
                                                  {Vec3d(1, 0, 0), Vec3d(1, 2, 0)},
                                                  {Vec3d(0.2, 0, 0), Vec3d(0.2, 2, 0)}};
    const std::vector<OutlineSegment2> outer = outer_outline(lines, PhotoPlane::Front, {0.0, 0.5, 1.0, 1.5, 2.0});
    const std::vector<double> d = distances_to_outline({Vec2d(0.3, 1.0), Vec2d(1.2, 1.0), Vec2d(0.0, 2.5)}, outer);
    EXPECT_NEAR(d[0], 0.7, 1e-12);
    EXPECT_NEAR(d[1], 0.2, 1e-12);
    EXPECT_NEAR(d[2], 0.5, 1e-12);  // above the top join
}

}  // namespace
}  // namespace kao
