// PatchNetwork topology: shared borders (either direction) and shared corners.
#include "surface/patch_network.h"
#include "support/patches.h"
#include <gtest/gtest.h>
#include <set>

namespace kao {
namespace {

// Reverses a patch's u direction (same surface, mirrored parameterisation).
BiquarticPatch flip_u(const BiquarticPatch& p) {
    BiquarticPatch q;
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) q.cp(i, j) = p.cp(4 - i, j);
    return q;
}

TEST(PatchNetwork, GridOfSubPatchesSharesItsInnerBorders) {
    const BiquarticPatch p = test::random_patch(1);
    std::vector<BiquarticPatch> grid;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) grid.push_back(p.sub_patch(i * 0.5, i * 0.5 + 0.5, j * 0.5, j * 0.5 + 0.5));
    const PatchNetwork net(grid);
    int shared = 0;
    for (const Border& b : net.borders()) shared += b.shared;
    EXPECT_EQ(shared, 4);
    EXPECT_EQ(net.borders().size(), 12u);  // 4 shared + 8 on the outline
    EXPECT_EQ(net.border_of(0, PatchEdge::U1), net.border_of(1, PatchEdge::U0));
    EXPECT_EQ(net.border_of(0, PatchEdge::W1), net.border_of(2, PatchEdge::W0));
    // The centre corner is one vertex for all four patches; 9 corners in all.
    EXPECT_EQ(net.corner_count(), 9u);
    EXPECT_EQ(net.corner_of(0, 2), net.corner_of(3, 0));
    EXPECT_EQ(net.corner_of(1, 3), net.corner_of(2, 1));
    EXPECT_EQ(net.corner_of(0, 2), net.corner_of(1, 3));
}

TEST(PatchNetwork, ReversedNeighbourIsStillShared) {
    const BiquarticPatch p = test::random_patch(2);
    auto [a, b] = p.split_w(0.4);
    const PatchNetwork net({a, flip_u(b)});
    const Border& border = net.borders()[net.border_of(0, PatchEdge::W1)];
    ASSERT_TRUE(border.shared);
    EXPECT_TRUE(border.reversed);
    EXPECT_EQ(net.corner_count(), 6u);
    EXPECT_EQ(net.corner_of(0, 3), net.corner_of(1, 1));  // a's (0,1) is flipped b's (1,0)
}

TEST(PatchNetwork, ClosedRingHasNoOpenBorder) {
    const PatchNetwork net(test::ring_patches(8, 6));
    for (const Border& b : net.borders()) EXPECT_TRUE(b.shared);
    EXPECT_EQ(net.borders().size(), 2u * 8 * 6);
    EXPECT_EQ(net.corner_count(), 8u * 6);
}

TEST(PatchNetwork, NearlyCoincidentBordersWithinToleranceAreJoined) {
    const BiquarticPatch p = test::random_patch(4);
    auto [a, b] = p.split_u(0.5);
    BiquarticPatch moved = b;
    moved.cp(0, 2) += Vec3d(1e-12, 0, 0);
    auto count_shared = [](const PatchNetwork& n) {
        int shared = 0;
        for (const Border& br : n.borders()) shared += br.shared;
        return shared;
    };
    EXPECT_EQ(count_shared(PatchNetwork({a, moved})), 1);
    moved.cp(0, 2) += Vec3d(1e-3, 0, 0);
    EXPECT_EQ(count_shared(PatchNetwork({a, moved})), 0);
}

}  // namespace
}  // namespace kao
