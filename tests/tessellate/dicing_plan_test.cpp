// The dicing plan's memo: a network whose control points moved in one place is planned count for
// count as plan_dicing plans it from scratch, with only the patches that changed worked out again,
// for the length rule alone and for a frame's rate (the flatness rule, hidden patches coarser).
#include "scene/camera_path.h"
#include "surface/spline_surface.h"
#include "tessellate/dicing_plan.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstring>

namespace kao {
namespace {

DicingCamera camera_at(const Vec3d& eye) {
    DicingCamera c;
    c.world_to_camera = look_at_matrix(eye, Vec3d(0, 0, 0), 0).inverse();
    c.width = 640;
    c.height = 480;
    c.focal_px = 35.0 / 36.0 * c.width;
    return c;
}

// A bumpy closed tube (u around, periodic; w along, open) as a spline: moving one control point
// moves the patches of the spans it acts on, and the network keeps its topology.
SplineSurface tube() {
    std::vector<double> around, along;
    for (int k = 0; k <= 16; ++k) around.push_back(k);
    for (int k = 0; k <= 8; ++k) along.push_back(k);
    SplineSurface s(QuarticSpline(around, true), QuarticSpline(along, false));
    for (int j = 0; j < s.nw(); ++j)
        for (int i = 0; i < s.nu(); ++i) {
            const double a = 2 * kPi * i / s.nu(), r = 0.5 + 0.08 * std::sin(3.0 * a + j);
            s.control(i, j) = Vec3d(r * std::cos(a), -1.0 + 0.1 * j, r * std::sin(a));
        }
    return s;
}

size_t changed_patches(const PatchNetwork& a, const PatchNetwork& b) {
    size_t n = 0;
    for (uint32_t p = 0; p < a.size(); ++p)
        n += std::memcmp(a.patch(p).net().data(), b.patch(p).net().data(), sizeof(BiquarticPatch::Net)) != 0;
    return n;
}

// How many patches two plans of one network count differently.
size_t differing(const std::vector<PatchDicing>& a, const std::vector<PatchDicing>& b) {
    if (a.size() != b.size()) return std::max(a.size(), b.size());
    size_t n = 0;
    for (size_t p = 0; p < a.size(); ++p) n += !(a[p] == b[p]);
    return n;
}

void expect_memo_plans_as_from_scratch(const DicingRate& rate, const std::string& what) {
    SCOPED_TRACE(what);
    const DicingCamera cam = camera_at(Vec3d(0.3, 0.2, 2.0));
    SplineSurface s = tube();
    const PatchNetwork before(s.patches());
    DicingMemo memo(cam, rate);
    EXPECT_EQ(differing(memo.plan(before), plan_dicing(before, cam, rate)), 0u);
    EXPECT_EQ(memo.patches_planned(), before.size()) << "a first network is planned whole";
    // A point toward the camera pushed out (a bump that needs more segments) and one around the
    // back pulled in.
    s.control(4, 8) *= Vec3d(1.6, 1.0, 1.6);
    s.control(24, 6) *= Vec3d(0.8, 1.0, 0.8);
    const PatchNetwork after(s.patches());
    ASSERT_TRUE(same_topology(before, after));
    const size_t changed = changed_patches(before, after);
    ASSERT_GT(changed, 0u);
    ASSERT_LT(changed * 3, after.size()) << "a point acts on the spans around it";
    const std::vector<PatchDicing> fresh = plan_dicing(after, cam, rate);
    EXPECT_GT(differing(fresh, plan_dicing(before, cam, rate)), 0u) << "the move changes some counts";
    EXPECT_EQ(differing(memo.plan(after), fresh), 0u);
    if (rate.coarser_hidden) {
        // The hidden-patch pass is made again for every network: a patch seen before and hidden
        // now (or the other way round) is planned again too.
        EXPECT_GE(memo.patches_planned(), changed);
    } else {
        EXPECT_EQ(memo.patches_planned(), changed);
    }
    // And back: the memo holds the counts of the last network it planned.
    EXPECT_EQ(differing(memo.plan(before), plan_dicing(before, cam, rate)), 0u);
}

TEST(DicingPlan, TheMemoPlansAMovedNetworkAsPlanDicingDoesWorkingOutOnlyWhatChanged) {
    expect_memo_plans_as_from_scratch(DicingRate{4.0, 4.0, 256}, "the length rule alone");
    DicingRate preview = DicingRate::for_frame(3.0, 4.0);
    preview.coarser_hidden = false;  // the fast preview's rate
    expect_memo_plans_as_from_scratch(preview, "the flatness rule");
    expect_memo_plans_as_from_scratch(DicingRate::for_frame(2.0, 4.0), "a frame's rate, hidden patches coarser");
}

TEST(DicingPlan, TheMemoPlansForOneCameraAndRate) {
    const DicingCamera cam = camera_at(Vec3d(0.3, 0.2, 2.0));
    const DicingRate rate = DicingRate::for_frame(3.0, 4.0);
    const DicingMemo memo(cam, rate);
    EXPECT_TRUE(memo.plans_for(cam, rate));
    EXPECT_FALSE(memo.plans_for(camera_at(Vec3d(0.3, 0.2, 2.1)), rate));
    DicingRate finer = rate;
    finer.pixels = 2.0;
    EXPECT_FALSE(memo.plans_for(cam, finer));
}

}  // namespace
}  // namespace kao
