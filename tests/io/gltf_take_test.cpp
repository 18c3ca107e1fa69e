// glTF takes: an animation of two ARKit-named morph weights (one spelt as kao's expression
// name) reads back at its keys and between them; a name that is not ARKit's or a STEP sampler
// is an error at its JSON pointer.
#include "base/error.h"
#include "io/gltf_take.h"
#include "support/gltf_builder.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

using nlohmann::json;

// A mesh with two morph targets named `names`, on node 0; one animation of its weights:
// times 0, 0.5, 1 s; jawOpen 0, 0.5, 1 and mouthSmileLeft 1, 0.25, 0.
test::GltfBuilder two_weights(const json& names) {
    test::GltfBuilder b;
    const int positions = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const int delta = b.floats({0, 0, 0.1f, 0, 0, 0.1f, 0, 0, 0.1f}, "VEC3");
    b.doc["meshes"] = json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", positions}}},
                                                                 {"targets", json::array({{{"POSITION", delta}},
                                                                                          {{"POSITION", delta}}})}}})},
                                    {"extras", {{"targetNames", names}}}}});
    b.doc["nodes"] = json::array({{{"mesh", 0}}});
    b.doc["scenes"] = json::array({{{"nodes", json::array({0})}}});
    const int times = b.floats({0, 0.5f, 1}, "SCALAR");
    const int weights = b.floats({0, 1, 0.5f, 0.25f, 1, 0}, "SCALAR");
    b.doc["animations"] = json::array(
        {{{"name", "take 3"},
          {"samplers", json::array({{{"input", times}, {"output", weights}, {"interpolation", "LINEAR"}}})},
          {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}})}}});
    return b;
}

TEST(TakeGltf, TwoMorphWeightsReadBack) {
    const test::ScratchDir dir("kao_take_gltf");
    const std::string path = two_weights({"jawOpen", "arkit/mouthSmileLeft"}).write_glb((dir / "take.glb").string());
    GltfTakeChoice by_name;
    by_name.given = by_name.by_name = true;
    by_name.name = "take 3";
    const CaptureTake take = load_gltf_take(path, by_name);
    const size_t jaw = size_t(arkit_shape_index("jawOpen")), smile = size_t(arkit_shape_index("mouthSmileLeft"));
    EXPECT_EQ(take.clock, CaptureTake::Clock::ShotStart);
    ASSERT_EQ(take.samples.size(), 3u);
    EXPECT_TRUE(take.has_curve[jaw] && take.has_curve[smile]);
    EXPECT_FALSE(take.has_curve[size_t(arkit_shape_index("jawLeft"))]);
    EXPECT_DOUBLE_EQ(take.samples[1].seconds, 0.5);
    EXPECT_DOUBLE_EQ(take.samples[1].weights[jaw], 0.5);
    EXPECT_DOUBLE_EQ(take.samples[1].weights[smile], 0.25);
    EXPECT_NEAR(take.sample(0.75).weights[jaw], 0.75, 1e-7);
    EXPECT_NEAR(take.sample(0.25).weights[smile], 0.625, 1e-7);
    EXPECT_EQ(take.sample(0.3).angles.head_yaw_deg, 0.0);
    EXPECT_EQ(load_gltf_take(path, GltfTakeChoice{}).samples.size(), 3u);  // the only animation
}

std::string error_of(const test::GltfBuilder& b, const std::string& pointer) {
    const test::ScratchDir dir("kao_take_gltf_bad");
    const std::string path = b.write_glb((dir / "take.glb").string());
    try {
        load_gltf_take(path, GltfTakeChoice{});
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.where(), pointer) << e.what();
        return e.what();
    }
    ADD_FAILURE() << "loaded";
    return "";
}

TEST(TakeGltf, MistakesNameThePointer) {
    std::string m = error_of(two_weights({"jawOpn", "mouthSmileLeft"}), "/meshes/0/extras/targetNames/0");
    EXPECT_NE(m.find("did you mean \"jawOpen\""), std::string::npos) << m;
    test::GltfBuilder step = two_weights({"jawOpen", "mouthSmileLeft"});
    step.doc["animations"][0]["samplers"][0]["interpolation"] = "STEP";
    error_of(step, "/animations/0/samplers/0/interpolation");
    test::GltfBuilder unnamed = two_weights({"jawOpen", "mouthSmileLeft"});
    unnamed.doc["meshes"][0].erase("extras");
    error_of(unnamed, "/meshes/0/extras/targetNames");
    test::GltfBuilder three = two_weights({"jawOpen", "mouthSmileLeft", "cheekPuff"});
    error_of(three, "/animations/0/samplers/0/output");
}

}  // namespace
}  // namespace kao
