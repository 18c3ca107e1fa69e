// Photo choice [S4.8]: each skin patch's photo from its mean normal (front-facing: front,
// side-facing or turned away: side, in between: a blend), the neck on the side photo, the face
// file's regions overriding that, and the band: front weights that change by a bounded step from
// patch to patch and continuously across every border.
#include "face/photo_choice.h"
#include "face/photo_regions.h"
#include "support/synthetic_face.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

// A flat square patch centred on `c` facing `n` (Pu x Pw = -n, the face grid's orientation: u
// round the head, w down it).
BiquarticPatch facing_square(const Vec3d& c, const Vec3d& n) {
    const Vec3d down(0, -1, 0), along = n.cross(Vec3d(0, 1, 0)).normalized() * -1.0;  // Pu x Pw = -n
    BiquarticPatch p;
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) p.cp(i, j) = c + along * (0.1 * (i - 2)) + down * (0.1 * (j - 2));
    return p;
}

// One ring of patches round the origin, patch k facing `k * 360 / n` degrees from +Z toward +X
// (u = k / n: its centre's u is (k + 0.5) / n), high on the head (w 0..0.2: not the neck).
SkinGrid ring(int n) {
    SkinGrid g;
    for (int k = 0; k < n; ++k) {
        const double a = 2 * kPi * k / n;
        const Vec3d dir(std::sin(a), 0, std::cos(a));
        g.patches.push_back(facing_square(dir, dir));
        g.u_breaks.push_back(double(k) / n);
    }
    g.u_breaks.push_back(1.0);
    g.w_breaks = {0.0, 0.2};
    return g;
}

// The synthetic head's skin as photographed.
const FaceSurface& synthetic_head() {
    static const FaceSurface s = build_face_surface(test::synthetic_face_input());
    return s;
}

// The skin patch whose parameter box holds (u, w).
size_t patch_at(const SkinGrid& g, double u, double w) {
    size_t ku = 0, kw = 0;
    while (ku + 2 < g.u_breaks.size() && g.u_breaks[ku + 1] <= u) ++ku;
    while (kw + 2 < g.w_breaks.size() && g.w_breaks[kw + 1] <= w) ++kw;
    return ku + size_t(g.spans_u()) * kw;
}

// A patch's centre in the layout's (u, w).
Vec2d centre(const SkinGrid& g, size_t k) {
    const size_t su = size_t(g.spans_u());
    return Vec2d(0.5 * (g.u_breaks[k % su] + g.u_breaks[k % su + 1]), 0.5 * (g.w_breaks[k / su] + g.w_breaks[k / su + 1]));
}

// The choice its outward mean normal gives (Pu x Pw points into the head on the face's grid).
PhotoSource by_normal(const SkinGrid& g, size_t k) { return source_by_normal(mean_normal(g.patches[k]) * -1.0); }

TEST(PhotoChoice, FromTheMeanNormal) {
    EXPECT_EQ(source_by_normal(Vec3d(0, 0, 1)), PhotoSource::Front);
    EXPECT_EQ(source_by_normal(Vec3d(std::sin(0.6), 0, std::cos(0.6))), PhotoSource::Front);  // 34 degrees
    EXPECT_EQ(source_by_normal(Vec3d(1, 0, 0)), PhotoSource::Side);
    EXPECT_EQ(source_by_normal(Vec3d(0, 1, 0)), PhotoSource::Side);  // the crown
    EXPECT_EQ(source_by_normal(Vec3d(0.1, -0.95, 0.1)), PhotoSource::Side);  // under the chin
    // Facing down the front (under the nose, the eyes' lower lids): the front photo sees it, the
    // side photo edge-on.
    EXPECT_EQ(source_by_normal(Vec3d(0, -0.8, 0.6)), PhotoSource::Front);
    EXPECT_EQ(source_by_normal(Vec3d(0, 0, -1)), PhotoSource::Side);  // the back of the head
    const Vec3d between(std::sin(52 * kPi / 180), 0, std::cos(52 * kPi / 180));
    EXPECT_EQ(source_by_normal(between), PhotoSource::Blend);
    EXPECT_NEAR(front_weight_by_normal(between), 0.52, 1e-9);  // (65 - 52) / (65 - 40)
    // The patch's own mean normal, as Pu x Pw (inward on the face's grid).
    EXPECT_NEAR(mean_normal(facing_square(Vec3d(0.0), Vec3d(1, 0, 0))).x, -1.0, 1e-12);
}

TEST(PhotoChoice, EachPatchOfARingByItsFacing) {
    TextureParameters params;
    params.band_patches = 1;  // no band: every patch keeps its own choice
    const PhotoChoice c = choose_photos(ring(8), params);
    ASSERT_EQ(c.patch_count(), 8u);
    EXPECT_EQ(c.source(0), PhotoSource::Front);  // facing the front camera
    EXPECT_EQ(c.source(1), PhotoSource::Blend);  // 45 degrees
    EXPECT_EQ(c.source(2), PhotoSource::Side);   // the subject's left
    EXPECT_EQ(c.source(4), PhotoSource::Side);   // the back
    EXPECT_EQ(c.source(6), PhotoSource::Side);   // the right
    EXPECT_EQ(c.source(7), PhotoSource::Blend);
    EXPECT_DOUBLE_EQ(c.patch_weight(0), 1.0);
    EXPECT_NEAR(c.patch_weight(1), 0.8, 1e-9);  // (65 - 45) / 25
    EXPECT_DOUBLE_EQ(c.patch_weight(2), 0.0);
}

TEST(PhotoChoice, TheSyntheticHeadFaceFrontSidesSideNeckSide) {
    const SkinGrid g = photographed_skin(synthetic_head());
    const PhotoChoice c = choose_photos(g, {});
    ASSERT_EQ(c.patch_count(), g.patches.size());
    EXPECT_EQ(c.source(patch_at(g, 0.556, 0.5)), PhotoSource::Front);  // the left cheek
    EXPECT_EQ(c.source(patch_at(g, 0.75, 0.40)), PhotoSource::Side);  // the subject's left tragion
    EXPECT_EQ(c.source(patch_at(g, 0.25, 0.40)), PhotoSource::Side);
    EXPECT_EQ(c.source(patch_at(g, 0.02, 0.30)), PhotoSource::Side);  // the back of the head
    // The neck: the side photo, on its sides (a blend by the normal) and on the throat (which
    // faces the front camera).
    EXPECT_EQ(c.source(patch_at(g, 0.64, 0.85)), PhotoSource::Side);
    EXPECT_EQ(by_normal(g, patch_at(g, 0.64, 0.85)), PhotoSource::Blend);
    EXPECT_EQ(c.source(patch_at(g, 0.5, 0.85)), PhotoSource::Side);
    EXPECT_EQ(by_normal(g, patch_at(g, 0.5, 0.85)), PhotoSource::Front);
    size_t blends = 0;
    for (size_t k = 0; k < c.patch_count(); ++k) blends += c.source(k) == PhotoSource::Blend;
    EXPECT_GT(blends, 10u);
    // Every choice above the neck is the normal's (the orientation was found outward).
    for (size_t k = 0; k < c.patch_count(); ++k) {
        if (!neck_region().contains(centre(g, k).x, centre(g, k).y)) {
            EXPECT_EQ(c.source(k), by_normal(g, k)) << "patch " << k;
        }
    }
}

TEST(PhotoChoice, RegionsOverrideALaterOneWinning) {
    const SkinGrid g = photographed_skin(synthetic_head());
    TextureParameters params;
    PhotoRegion cheeks;  // the middle of the face to the side photo
    cheeks.u0 = 0.4, cheeks.u1 = 0.6, cheeks.w0 = 0.3, cheeks.w1 = 0.5, cheeks.photo = PhotoSource::Side;
    PhotoRegion nose = cheeks;  // and back the nose's root to the front
    nose.u0 = 0.49, nose.u1 = 0.51, nose.photo = PhotoSource::Front;
    PhotoRegion neck = *named_photo_region("neck");  // the neck by its normal
    neck.photo.reset();
    PhotoRegion back;  // through u = 0: the back of the head blended
    back.u0 = 0.9, back.u1 = 0.1, back.w0 = 0.2, back.w1 = 0.4, back.photo = PhotoSource::Blend;
    params.regions = {cheeks, nose, neck, back};
    const PhotoChoice c = choose_photos(g, params);
    EXPECT_EQ(c.source(patch_at(g, 0.45, 0.42)), PhotoSource::Side);
    EXPECT_EQ(c.source(patch_at(g, 0.5, 0.42)), PhotoSource::Front);
    EXPECT_EQ(c.source(patch_at(g, 0.5, 0.85)), PhotoSource::Front);  // the throat, by its normal
    EXPECT_EQ(c.source(patch_at(g, 0.02, 0.30)), PhotoSource::Blend);
    EXPECT_EQ(c.source(patch_at(g, 0.98, 0.30)), PhotoSource::Blend);
    EXPECT_DOUBLE_EQ(c.target(patch_at(g, 0.02, 0.30)), 0.5);
    const size_t outside = patch_at(g, 0.62, 0.42);  // just beside the cheeks' region: its normal's
    EXPECT_EQ(c.source(outside), by_normal(g, outside));
}

TEST(PhotoChoice, OnePhotoEverywhere) {
    const SkinGrid g = photographed_skin(synthetic_head());
    TextureParameters params;
    params.blend = PhotoBlend::Front;
    const PhotoChoice front = choose_photos(g, params);
    params.blend = PhotoBlend::Side;
    const PhotoChoice side = choose_photos(g, params);
    for (size_t k = 0; k < g.patches.size(); ++k) {
        EXPECT_EQ(front.front_weight(k, 0.3, 0.7), 1.0);
        EXPECT_EQ(side.front_weight(k, 0.3, 0.7), 0.0);
    }
    EXPECT_EQ(PhotoChoice::everywhere(PhotoSource::Side).front_weight(3, 0.5, 0.5), 0.0);
}

// The band: neighbouring patches' weights differ by at most 1 / band_patches, targets that
// already change slowly are kept, and the seam between the chin (front) and the neck (side) is
// spread over several patches rather than cut.
TEST(PhotoChoice, TheBandBoundsTheStepBetweenNeighbours) {
    const SkinGrid g = photographed_skin(synthetic_head());
    for (int band : {1, 3, 5}) {
        TextureParameters params;
        params.band_patches = band;
        const PhotoChoice c = choose_photos(g, params);
        const int su = g.spans_u(), sw = g.spans_w();
        double largest_target_step = 0, largest_step = 0;
        for (int kw = 0; kw < sw; ++kw)
            for (int ku = 0; ku < su; ++ku) {
                const size_t k = size_t(ku + su * kw);
                for (const size_t n : {size_t((ku + 1) % su + su * kw), size_t(ku + su * std::min(kw + 1, sw - 1))}) {
                    largest_step = std::max(largest_step, std::abs(c.patch_weight(k) - c.patch_weight(n)));
                    largest_target_step = std::max(largest_target_step, std::abs(c.target(k) - c.target(n)));
                }
            }
        EXPECT_LE(largest_step, 1.0 / band + 1e-9) << band;
        EXPECT_GE(largest_target_step, 0.99);  // the chin next to the neck: a hard seam in the targets
        if (band > 1) {
            EXPECT_LT(largest_step, largest_target_step - 0.3) << band;
        }
        // Deep in the cheek and at the back, the choice itself.
        if (band <= 3) {
            EXPECT_DOUBLE_EQ(c.patch_weight(patch_at(g, 0.556, 0.5)), 1.0) << band;
        }
        EXPECT_DOUBLE_EQ(c.patch_weight(patch_at(g, 0.02, 0.30)), 0.0) << band;
    }
}

// Within a patch the weight comes from its corners, each shared with its neighbours: the weight is
// the same from both sides of every border, so the render has no seam.
TEST(PhotoChoice, TheWeightIsContinuousAcrossEveryBorder) {
    const SkinGrid g = photographed_skin(synthetic_head());
    const PhotoChoice c = choose_photos(g, {});
    const int su = g.spans_u(), sw = g.spans_w();
    for (int kw = 0; kw < sw; ++kw)
        for (int ku = 0; ku < su; ++ku) {
            const size_t k = size_t(ku + su * kw), right = size_t((ku + 1) % su + su * kw);
            for (double t : {0.0, 0.3, 1.0}) {
                EXPECT_DOUBLE_EQ(c.front_weight(k, 1.0, t), c.front_weight(right, 0.0, t));
                if (kw + 1 < sw) {
                    EXPECT_DOUBLE_EQ(c.front_weight(k, t, 1.0), c.front_weight(k + size_t(su), t, 0.0));
                }
            }
        }
    // At the crown's pole every patch of the first row meets: one weight.
    for (int ku = 1; ku < su; ++ku) EXPECT_DOUBLE_EQ(c.front_weight(size_t(ku), 0.5, 0.0), c.front_weight(0, 0.2, 0.0));
}

}  // namespace
}  // namespace kao
