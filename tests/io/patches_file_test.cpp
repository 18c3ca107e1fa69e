// The --patches-out file: every patch's net, part and four edges; shared edges name each other
// as neighbours, G1 and C2 joins as given, a lone patch's edges open.
#include "io/patches_file.h"
#include "support/patches.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

TEST(PatchesFile, SharedEdgesNameEachOtherAndKeepTheirJoins) {
    const PatchNetwork net(test::ring_patches(4, 3));
    std::vector<FacePart> parts(net.size(), FacePart::Skin);
    parts[1] = FacePart::Teeth;
    const EdgeRef g1{2, PatchEdge::U1};
    const nlohmann::json j = patches_json(net, parts, {g1});
    EXPECT_EQ(j["kao_patches"], 1);
    const nlohmann::json& patches = j["patches"];
    ASSERT_EQ(patches.size(), net.size());
    EXPECT_EQ(patches[1]["part"], "teeth");
    EXPECT_EQ(patches[0]["part"], "skin");
    int g1_edges = 0;
    for (uint32_t p = 0; p < net.size(); ++p) {
        const nlohmann::json& cps = patches[p]["control_points"];
        ASSERT_EQ(cps.size(), 25u);
        const Vec3d c = net.patch(p).cp(3, 2);  // index i + 5 j
        EXPECT_EQ(cps[3 + 5 * 2], nlohmann::json({c.x, c.y, c.z}));
        ASSERT_EQ(patches[p]["edges"].size(), 4u);
        for (int e = 0; e < 4; ++e) {
            const nlohmann::json& edge = patches[p]["edges"][e];
            ASSERT_TRUE(edge.contains("neighbour")) << p << " " << e;  // the ring is closed
            const uint32_t q = edge["neighbour"];
            const int qe = edge["neighbour_edge"];
            const nlohmann::json& back = patches[q]["edges"][qe];
            EXPECT_EQ(back["neighbour"], p);
            EXPECT_EQ(back["neighbour_edge"], e);
            EXPECT_EQ(back["join"], edge["join"]);
            g1_edges += edge["join"] == "G1";
            if (edge["join"] != "G1") EXPECT_EQ(edge["join"], "C2");
        }
    }
    EXPECT_EQ(g1_edges, 2);  // the one G1 border, seen from both its sides
    EXPECT_EQ(patches[2]["edges"][int(PatchEdge::U1)]["join"], "G1");
}

TEST(PatchesFile, ALonePatchsEdgesAreOpen) {
    const PatchNetwork net(std::vector<BiquarticPatch>{test::random_patch(5)});
    const nlohmann::json j = patches_json(net, {FacePart::Cavity}, {});
    EXPECT_EQ(j["patches"][0]["part"], "cavity");
    for (const nlohmann::json& edge : j["patches"][0]["edges"]) {
        EXPECT_EQ(edge["join"], "open");
        EXPECT_FALSE(edge.contains("neighbour"));
    }
}

}  // namespace
}  // namespace kao
