// MeshVertices: a mesh diced once is re-evaluated on the network of another time. On the
// network it was diced on it gives the dicing's own vertices back; on a deformed network every
// vertex lies on the deformed surface at each triangle corner's own (u, w), border vertices
// included (whichever side's patch they name), so the mesh stays closed as the surface moves.
#include "support/patches.h"
#include "tessellate/dice.h"
#include "tessellate/mesh_vertices.h"
#include "scene/camera_path.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

DicingCamera ring_camera() {
    DicingCamera c;
    c.world_to_camera = look_at_matrix(Vec3d(0.4, 1.6, 3.2), Vec3d(0, 0, 0), 0).inverse();
    c.focal_px = 300;
    c.width = 320;
    c.height = 180;
    return c;
}

// The ring at time t: every control point moved by a shear, an uneven swell and a drift that
// grow with t (not rigid, but affine, so the borders stay C2 and normals agree across them).
PatchNetwork ring_at(double t) {
    std::vector<BiquarticPatch> patches = test::ring_patches(8, 6);
    for (BiquarticPatch& p : patches)
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 5; ++i) {
                Vec3d& c = p.cp(i, j);
                c = Vec3d(c.x * (1 + 0.2 * t) + 0.3 * t * c.y, c.y * (1 - 0.3 * t) + 0.2 * t * c.z, c.z - 0.4 * t);
            }
    return PatchNetwork(std::move(patches));
}

// `net` diced for the ring camera at `pixels` per edge.
TriangleMesh ring_mesh(const PatchNetwork& net, double pixels) {
    DicingRate rate;
    rate.pixels = pixels;
    return dice(net, ring_camera(), rate);
}

TEST(MeshVertices, OnItsOwnNetworkTheDicedVerticesComeBack) {
    const PatchNetwork net = ring_at(0.3);
    const TriangleMesh mesh = ring_mesh(net, 4);
    const MeshVertices v = vertices_on(mesh, net);
    ASSERT_EQ(v.positions.size(), mesh.positions.size());
    // The inner grids are evaluated as the dicing did: exactly; the border and corner vertices
    // from their stored (float) (u, w): to float precision.
    std::vector<bool> inner(mesh.positions.size(), false);
    for (const TriangleMesh::InnerGrid& g : mesh.inner_grids)
        for (int k = 0; k < (g.nu - 1) * (g.nw - 1); ++k) inner[g.first_vertex + uint32_t(k)] = true;
    size_t exact = 0;
    for (size_t i = 0; i < v.positions.size(); ++i) {
        if (inner[i]) {
            ASSERT_EQ(v.positions[i], mesh.positions[i]) << i;
            ASSERT_EQ(v.normals[i], mesh.normals[i]) << i;
            ++exact;
        }
        ASSERT_LT((v.positions[i] - mesh.positions[i]).length(), 1e-5f) << i;
        ASSERT_GT(v.normals[i].dot(mesh.normals[i]), 0.99999f) << i;
    }
    EXPECT_GT(exact, mesh.positions.size() / 3);
}

TEST(MeshVerticesDeforming, VerticesAtEachTimeLieOnThatTimesSurface) {
    const TriangleMesh mesh = ring_mesh(ring_at(0.5), 4);  // diced once, at the frame
    for (double t : {0.0, 0.25, 1.0}) {
        const PatchNetwork net = ring_at(t);
        const MeshVertices v = vertices_on(mesh, net);
        float moved = 0;
        for (size_t k = 0; k < mesh.indices.size(); ++k) {
            // Each corner evaluated on its own triangle's patch (the other side's on a border).
            const BiquarticPatch& patch = net.patch(mesh.triangle_patch[k / 3]);
            const Vec2f uw = mesh.corner_uw[k];
            const Vec3f expected = to_float(patch.evaluate(uw.x, uw.y));
            const uint32_t vertex = mesh.indices[k];
            ASSERT_LT((v.positions[vertex] - expected).length(), 2e-5f) << "time " << t << " corner " << k;
            ASSERT_GT(v.normals[vertex].dot(to_float(patch.normal(uw.x, uw.y))), 0.9999f) << "time " << t;
            moved = std::max(moved, (v.positions[vertex] - mesh.positions[vertex]).length());
        }
        EXPECT_GT(moved, 0.1f) << "time " << t;  // the surface did move from the frame's
    }
}

// Two flat patches side by side, `gap` apart along x.
PatchNetwork two_tiles(double gap) {
    std::vector<BiquarticPatch> tiles(2);
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 5; ++i) tiles[k].cp(i, j) = Vec3d(k * (1 + gap) + i * 0.25, j * 0.25, 0);
    return PatchNetwork(std::move(tiles));
}

TEST(MeshVertices, AnotherTopologyIsRefused) {
    const PatchNetwork net = ring_at(0);
    const TriangleMesh mesh = ring_mesh(net, 8);
    std::vector<BiquarticPatch> fewer(net.patches().begin(), net.patches().end() - 6);
    EXPECT_THROW(vertices_on(mesh, PatchNetwork(fewer)), std::invalid_argument);
    EXPECT_FALSE(same_topology(net, PatchNetwork(fewer)));
    EXPECT_TRUE(same_topology(net, ring_at(1)));  // deformed, joined the same way
    // Tiles that touch, then part: the shared border (one row of vertices) would tear.
    EXPECT_TRUE(same_topology(two_tiles(0), two_tiles(0)));
    EXPECT_FALSE(same_topology(two_tiles(0), two_tiles(0.1)));
    EXPECT_FALSE(same_topology(two_tiles(0.1), two_tiles(0)));
}

}  // namespace
}  // namespace kao
