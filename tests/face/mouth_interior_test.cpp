// The mouth's interior [S3.4, S4.6]: the oral cavity is a closed surface inside the skin, behind
// the lips; the teeth rows sit behind the lips, the upper above the lower, and the lower row turns
// with the jaw.
#include "base/error.h"
#include "face/face_layout.h"
#include "face/face_surface.h"
#include "support/synthetic_face.h"
#include "surface/patch_network.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

TEST(MouthInterior, TheCavityIsClosedAndInsideTheSkin) {
    const FaceSurface f = build_face_surface(test::synthetic_face_input());
    const PatchNetwork cavity(f.mouth.cavity.patches());
    for (const Border& b : cavity.borders()) EXPECT_TRUE(b.shared || b.collapsed);
    EXPECT_EQ(f.mouth.interference_samples, 0);
    // Behind the stomion, between the corners.
    const Vec3d sto = f.fit("sto")->on_surface;
    const Vec3d front = f.mouth.cavity.evaluate(0.25, 0.5);  // the +z side of the ellipsoid
    EXPECT_LT(front.z, sto.z);
    EXPECT_GT(front.z, sto.z - 0.5 * (f.fit("ch_l")->on_surface - f.fit("ch_r")->on_surface).length());
}

TEST(MouthInterior, TeethSitBehindTheLipsAndTheLowerRowFollowsTheJaw) {
    FaceBuildInput in = test::synthetic_face_input();
    const FaceSurface closed = build_face_surface(in);
    ASSERT_TRUE(closed.mouth.teeth[0] && closed.mouth.teeth[1]);
    const Vec3d sto = closed.fit("sto")->on_surface;
    double max_z = -1e9;
    for (const auto& row : closed.mouth.teeth)
        for (const Vec3d& c : row->controls()) max_z = std::max(max_z, c.z);
    EXPECT_LT(max_z, sto.z);  // every control point (so the whole row) behind the lips
    const Vec3d upper = closed.mouth.teeth[0]->evaluate(0.5, 0.5), lower = closed.mouth.teeth[1]->evaluate(0.5, 0.5);
    EXPECT_GT(upper.y, lower.y);

    in.params.mouth.lips_part_deg = 12;
    const FaceSurface open = build_face_surface(in);
    // The upper row stays; the lower row turns by the jaw angle about the jaw axis.
    EXPECT_EQ(closed.mouth.teeth[0]->controls(), open.mouth.teeth[0]->controls());
    const JawAxis& jaw = open.jaw;
    const Vec3d a = closed.mouth.teeth[1]->control(3, 4) - jaw.point, b = open.mouth.teeth[1]->control(3, 4) - jaw.point;
    const Vec3d ax = jaw.direction.normalized();
    const Vec3d pa = a - ax * a.dot(ax), pb = b - ax * b.dot(ax);
    EXPECT_NEAR(std::acos(pa.normalized().dot(pb.normalized())), 12 * kPi / 180, 1e-9);
    EXPECT_LT(b.y, a.y);  // downward

    in.params.teeth.enabled = false;
    EXPECT_FALSE(build_face_surface(in).mouth.teeth[0]);
}

TEST(FaceSurface, LocalCorrectionsAreAddedOnEveryRebuild) {
    FaceBuildInput in = test::synthetic_face_input();
    const FaceSurface base = build_face_surface(in);
    const std::pair<int, int> cp{5, 20};
    in.params.local_corrections[cp] = Vec3d(0.001, -0.002, 0.003);
    const FaceSurface corrected = build_face_surface(in);
    EXPECT_EQ(corrected.fine.control(cp.first, cp.second), base.fine.control(cp.first, cp.second) + Vec3d(0.001, -0.002, 0.003));
    // Another point moved: the correction rides on the new S3.2 positions.
    for (FeaturePoint& p : in.points)
        if (p.name == "gn") p.position.z += 0.002;
    const FaceSurface moved = build_face_surface(in);
    in.params.local_corrections.clear();
    const FaceSurface moved_plain = build_face_surface(in);
    EXPECT_EQ(moved.fine.control(cp.first, cp.second), moved_plain.fine.control(cp.first, cp.second) + Vec3d(0.001, -0.002, 0.003));
    // Outside the grid: a clear error.
    in.params.local_corrections[{100000, 3}] = Vec3d(0.0);
    EXPECT_THROW(build_face_surface(in), InputError);
}

TEST(FaceSurface, GlobalOffsetsMoveTheCoarseShape) {
    FaceBuildInput in = test::synthetic_face_input();
    const FaceSurface base = build_face_surface(in);
    in.params.global_offsets[{4, 3}] = Vec2d(0.004, 0.0);
    const FaceSurface shifted = build_face_surface(in);
    double moved = 0;
    for (size_t k = 0; k < base.fine.controls().size(); ++k)
        moved = std::max(moved, (shifted.fine.controls()[k] - base.fine.controls()[k]).length());
    EXPECT_GT(moved, 1e-4);
    for (const FeatureFit& fit : shifted.fits) EXPECT_LE(fit.residual, 1e-9 * shifted.face_width) << fit.name;
}

}  // namespace
}  // namespace kao
