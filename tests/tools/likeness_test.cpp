// The likeness bench (tools/bench --likeness, tools/src/likeness.h): its figures tell
// a face's own head from another head, its JSON lines carry every view and region, and a
// reference that is not a head (a cube round the face, an empty file, points without triangles) is exit 2 naming the file.
#include "support/gltf_builder.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <filesystem>

namespace {

namespace fs = std::filesystem;
using kao::test::run_tool;
using kao::test::ScratchDir;

const std::string kSource = KAO_SOURCE_DIR;

// A model test head's mesh, made again by tools/make-test-head.
fs::path model_head(const std::string& name, const ScratchDir& dir) {
    const fs::path glb = dir / (name + ".glb");
    const auto made = run_tool(kSource + "/tools/make-test-head",
                               kSource + "/scenes/faces/test-heads/" + name + " --glb-out " + glb.string() +
                                   " --landmarks-out " + (dir / (name + "-landmarks.json")).string(),
                               dir);
    EXPECT_EQ(made.code, 0) << made.err;
    return glb;
}

nlohmann::json likeness(const std::string& face, const fs::path& reference, const ScratchDir& dir) {
    const auto run = run_tool(KAO_BENCH_BINARY, "--likeness " + face + " " + reference.string() + " --size 160", dir);
    EXPECT_EQ(run.code, 0) << run.err;
    return nlohmann::json::parse(run.out);
}

TEST(LikenessBench, AFacesOwnHeadIsNearerThanAnotherHead) {
    ScratchDir dir("likeness");
    const std::string face = kSource + "/scenes/faces/test-heads/model-a/face.json";
    const nlohmann::json own = likeness(face, model_head("model-a", dir), dir);
    const nlohmann::json other = likeness(face, model_head("model-b", dir), dir);
    for (const char* figure : {"normal_angle_p50_deg", "normal_angle_p95_deg", "normal_over_30_deg_fraction", "mask_iou"})
        ASSERT_TRUE(own.contains(figure) && other.contains(figure)) << figure;
    EXPECT_LT(own["normal_angle_p50_deg"].get<double>(), other["normal_angle_p50_deg"].get<double>());
    EXPECT_LT(own["normal_angle_p95_deg"].get<double>(), other["normal_angle_p95_deg"].get<double>());
    EXPECT_GT(own["mask_iou"].get<double>(), other["mask_iou"].get<double>());
    EXPECT_GT(own["mask_iou"].get<double>(), 0.9);
    EXPECT_LT(own["normal_angle_p50_deg"].get<double>(), 10.0);
    // Ten views, four regions whose shares of the compared pixels add up to all of them.
    ASSERT_EQ(own["per_view"].size(), 10u);
    for (const char* view : {"front", "left", "back", "right", "below", "above"})
        EXPECT_GT(own["per_view"][view]["compared_pixels"].get<double>(), 0.0) << view;
    double share = 0;
    for (const char* region : {"face", "ears", "skull", "neck"}) {
        ASSERT_TRUE(own["per_region"].contains(region)) << region;
        share += own["per_region"][region]["share_of_compared_pixels"].get<double>();
    }
    EXPECT_NEAR(share, 1.0, 1e-9);
}

// The bench on model-a's face against `reference` (one mesh primitive, or none when empty):
// exit 2 with a message naming the file and containing `expected`.
void expect_refused(const ScratchDir& dir, const std::string& file, const nlohmann::json& primitive,
                    kao::test::GltfBuilder& glb, const std::string& expected) {
    if (!primitive.is_null()) {
        glb.doc["meshes"] = {{{"primitives", {primitive}}}};
        glb.doc["nodes"] = {{{"mesh", 0}}};
        glb.doc["scenes"] = {{{"nodes", {0}}}};
    }
    const std::string path = glb.write_glb((dir / file).string());
    const std::string face = kSource + "/scenes/faces/test-heads/model-a/face.json";
    const auto run = run_tool(KAO_BENCH_BINARY, "--likeness " + face + " " + path + " --size 64", dir);
    EXPECT_EQ(run.code, 2) << file;
    EXPECT_NE(run.err.find(file), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(expected), std::string::npos) << run.err;
}

TEST(LikenessBench, AReferenceThatIsNotAHeadIsExitTwoNamingIt) {
    ScratchDir dir("likeness_bad");
    // A cube round the whole head (the model's centimetres): it lies nowhere near the face's points.
    std::vector<float> p;
    for (int k = 0; k < 8; ++k)
        for (int a = 0; a < 3; ++a) p.push_back((k >> a) & 1 ? 30.0f : -30.0f);
    const std::vector<uint32_t> quads = {0, 1, 3, 2, 4, 6, 7, 5, 0, 4, 5, 1, 2, 3, 7, 6, 0, 2, 6, 4, 1, 5, 7, 3};
    std::vector<uint32_t> tris;
    for (size_t q = 0; q < quads.size(); q += 4)
        for (uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) tris.push_back(quads[q + k]);
    kao::test::GltfBuilder cube;
    expect_refused(dir, "cube.glb",
                   {{"attributes", {{"POSITION", cube.floats(p, "VEC3")}}}, {"indices", cube.accessor(tris, "SCALAR")}},
                   cube, "expected a head");
    // An empty GLB: no meshes at all.
    kao::test::GltfBuilder empty;
    expect_refused(dir, "empty.glb", nullptr, empty, "mesh");
    // A mesh with no triangles: the cube's corners as points.
    kao::test::GltfBuilder dots;
    expect_refused(dir, "points.glb", {{"attributes", {{"POSITION", dots.floats(p, "VEC3")}}}, {"mode", 0}}, dots,
                   "TRIANGLES");
}

}  // namespace
