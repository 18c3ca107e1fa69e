// The head model's openings [S4.5, S4.6]: boundary loops found by edge counting, each a closed
// chain; on the ICT model they are the two eyes' lid margins, the lips' inner line and the neck.
#include "face/head_openings.h"
#include "io/head_model_file.h"
#include <gtest/gtest.h>
#include <set>

namespace kao {
namespace {

// Consecutive vertices of a loop (and its last and first) share a triangle edge.
bool is_closed_chain(const std::vector<int>& loop, const std::vector<std::array<int, 3>>& triangles) {
    std::set<std::pair<int, int>> edges;
    for (const auto& t : triangles)
        for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
    for (size_t k = 0; k < loop.size(); ++k)
        if (!edges.count(std::minmax(loop[k], loop[(k + 1) % loop.size()]))) return false;
    return true;
}

// A 4 x 4 grid of vertices (3 x 3 quads, two triangles each) with its middle quad left out.
std::vector<std::array<int, 3>> grid_with_a_hole() {
    std::vector<std::array<int, 3>> t;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
            if (i == 1 && j == 1) continue;
            const int a = i + 4 * j, b = a + 1, c = a + 4, d = a + 5;
            t.push_back({a, b, d});
            t.push_back({a, d, c});
        }
    return t;
}

TEST(HeadOpenings, BoundaryLoopsAreClosedChainsStartingAtTheirLowestVertex) {
    const auto t = grid_with_a_hole();
    const auto loops = boundary_loops(t);
    ASSERT_EQ(loops.size(), 2u);
    EXPECT_EQ(loops[0].size(), 12u);  // the grid's rim
    EXPECT_EQ(loops[0].front(), 0);
    EXPECT_EQ(loops[1].size(), 4u);  // the hole: 5, 6, 10, 9 in some order
    EXPECT_EQ(loops[1].front(), 5);
    EXPECT_EQ(std::set<int>(loops[1].begin(), loops[1].end()), (std::set<int>{5, 6, 9, 10}));
    for (const auto& l : loops) EXPECT_TRUE(is_closed_chain(l, t));
}

TEST(HeadOpenings, TheModelsEyesAndMouthAreItsOpenings) {
    const HeadModel& m = *shared_head_model();
    const HeadOpenings& o = m.openings;
    auto centroid = [&](const std::vector<int>& loop) {
        Vec3d c(0.0);
        for (int v : loop) c += m.vertex(m.neutral, v);
        return c / double(loop.size());
    };
    for (const auto* loop : {&o.eye[0], &o.eye[1], &o.mouth}) {
        EXPECT_GT(loop->size(), 20u);
        EXPECT_TRUE(is_closed_chain(*loop, m.triangles));
    }
    const Vec3d l = centroid(o.eye[0]), r = centroid(o.eye[1]), mouth = centroid(o.mouth);
    EXPECT_GT(l.x, 2.0);  // cm: the subject's left is +x
    EXPECT_LT(r.x, -2.0);
    EXPECT_NEAR(mouth.x, 0.0, 0.1);
    EXPECT_LT(mouth.y, l.y - 4.0);
    // The mouth's loop runs round the stomion, between the corners.
    EXPECT_LT((mouth - m.landmark(m.neutral, "sto")).length(), 1.5);
}

}  // namespace
}  // namespace kao
