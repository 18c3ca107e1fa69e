// Silhouette curves: on a paraboloid z = x^2 + y^2 seen along v = (1, 0, 0.3) the normal
// (-2x, -2y, 1) is perpendicular to v exactly on the line x = 0.15, across the whole surface; and
// several views at once give each view's own segments.
#include "surface/silhouette.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

// The paraboloid over [-1, 1]^2 as one bi-quartic patch: x and y are linear in u and w, and the
// quartic Bernstein coefficients of (2t - 1)^2 are 1, 0, -1/3, 0, 1.
BiquarticPatch paraboloid() {
    const double sq[5] = {1, 0, -1.0 / 3.0, 0, 1};
    BiquarticPatch p;
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) p.cp(i, j) = Vec3d(-1 + i / 2.0, -1 + j / 2.0, sq[i] + sq[j]);
    return p;
}

TEST(Silhouette, IsWhereTheNormalIsPerpendicularToTheView) {
    const BiquarticPatch whole = paraboloid();
    ASSERT_LT((whole.evaluate(0.3, 0.8) - Vec3d(-0.4, 0.6, 0.52)).length(), 1e-12);  // the shape is right
    // Four patches, so the curve crosses patch borders.
    const std::vector<BiquarticPatch> patches = {whole.sub_patch(0, 0.5, 0, 0.5), whole.sub_patch(0.5, 1, 0, 0.5),
                                                 whole.sub_patch(0, 0.5, 0.5, 1), whole.sub_patch(0.5, 1, 0.5, 1)};
    const auto segments = silhouette_segments(patches, Vec3d(1, 0, 0.3), 16);
    ASSERT_FALSE(segments.empty());
    double length = 0;
    for (const SilhouetteSegment& s : segments) {
        for (const Vec3d& p : {s.a, s.b}) {
            EXPECT_NEAR(p.x, 0.15, 2e-3);
            EXPECT_NEAR(p.z, p.x * p.x + p.y * p.y, 2e-3);  // on the surface, to the sampling
        }
        length += (s.b - s.a).length();
    }
    // The whole curve x = 0.15, z = x^2 + y^2 for y in [-1, 1]: arc length int sqrt(1 + 4y^2).
    const double arc = std::sqrt(5.0) + std::asinh(2.0) / 2.0;
    EXPECT_NEAR(length, arc, 0.01 * arc);
}

TEST(Silhouette, NoneWhereTheSurfaceNeverTurnsAway) {
    // Seen from straight above, the paraboloid faces the viewer everywhere: no outline on it.
    EXPECT_TRUE(silhouette_segments({paraboloid()}, Vec3d(0, 0, 1), 16).empty());
}

TEST(Silhouette, SeveralViewsAtOnceAreEachViewsOwn) {
    const BiquarticPatch whole = paraboloid();
    const std::vector<BiquarticPatch> patches = {whole.sub_patch(0, 0.5, 0, 1), whole.sub_patch(0.5, 1, 0, 1)};
    const std::vector<Vec3d> views = {Vec3d(1, 0, 0.3), Vec3d(0, 0, 1), Vec3d(0.2, -1, 0.5)};
    const auto all = silhouette_segments(patches, views, 8);
    ASSERT_EQ(all.size(), 3u);
    for (size_t v = 0; v < views.size(); ++v) {
        const auto one = silhouette_segments(patches, views[v], 8);
        ASSERT_EQ(all[v].size(), one.size()) << v;
        for (size_t k = 0; k < one.size(); ++k) {
            EXPECT_EQ(all[v][k].a, one[k].a);
            EXPECT_EQ(all[v][k].b, one[k].b);
        }
    }
    EXPECT_TRUE(all[1].empty());
    EXPECT_FALSE(all[2].empty());
}

}  // namespace
}  // namespace kao
