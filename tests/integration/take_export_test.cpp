// A take exported round-trips its weights [issue 13, item 5, the take's half]: a shot whose face
// plays a glTF take of two ARKit curves, exported by `kao export`, reads back through the take
// reader with the same weights at every exported frame (the input's own linear interpolation at
// the frame times), so the export's morph animation is the take as kao played it.
#include "io/gltf_take.h"
#include "support/gltf_builder.h"
#include "support/live_link_csv.h"
#include "support/run_tool.h"
#include "io/gltf_model.h"
#include <gtest/gtest.h>
#include <set>
#include <nlohmann/json.hpp>
#include <fstream>

namespace kao {
namespace {

using nlohmann::json;

const std::vector<float> kTimes = {0, 0.1f, 0.2f};
const std::vector<float> kJaw = {0.0f, 0.8f, 0.2f}, kSmile = {1.0f, 0.5f, 0.0f};

double input_at(const std::vector<float>& v, double seconds) {
    const size_t i = seconds < kTimes[1] ? 0 : 1;
    const double t = (seconds - kTimes[i]) / (kTimes[i + 1] - kTimes[i]);
    return v[i] + (v[i + 1] - v[i]) * t;
}

void write_input_take(const std::string& path) {
    test::GltfBuilder b;
    std::vector<float> weights;
    for (size_t i = 0; i < kTimes.size(); ++i) weights.insert(weights.end(), {kJaw[i], kSmile[i]});
    test::add_morph_weight_take(b, {"jawOpen", "mouthSmileLeft"}, kTimes, weights);
    b.write_glb(path);
}

TEST(TakeExport, AnExportedTakeReadsBackWithItsWeights) {
    const test::ScratchDir dir("kao_take_export");
    test::write_arkit_expressions(dir.path);
    write_input_take((dir / "take.glb").string());
    const json face = {{"id", "lee"},
                       {"face", std::string(KAO_SOURCE_DIR) + "/scenes/faces/lee/face.json"},
                       {"expressions", dir.path.string()},
                       {"take", {{"gltf", "take.glb"}}}};
    const json shot = {{"kao_shot", 1},
                       {"format", {{"width", 320}, {"height", 180}}},
                       {"fps", 25},
                       {"frames", {1, 6}},
                       {"faces", json::array({face})},
                       {"camera", {{"keys", {{{"frame", 1}, {"position", {0, 0, 1.5}}, {"look_at", {0, 0, 0}}}}}}}};
    std::ofstream(dir / "shot.json") << shot.dump();
    const std::string glb = (dir / "out.glb").string();
    const test::ToolRun r = test::run_tool(KAO_BINARY, "export " + (dir / "shot.json").string() + " -o " + glb + " --dicing-rate 16 --texture-size 512", dir);
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    // The morph targets carry ARKit's own names, so the .glb plays in ARKit-aware tools.
    const tinygltf::Model model = load_gltf_model(glb);
    ASSERT_FALSE(model.meshes.empty());
    std::set<std::string> names;
    const tinygltf::Value& list = model.meshes[0].extras.Get("targetNames");
    for (size_t k = 0; k < list.ArrayLen(); ++k) names.insert(list.Get(int(k)).Get<std::string>());
    EXPECT_TRUE(names.count("jawOpen") && names.count("mouthSmileLeft")) << model.meshes[0].extras.Has("targetNames");
    EXPECT_FALSE(names.count("arkit/jawOpen"));
    const CaptureTake back = load_gltf_take(glb, GltfTakeChoice{});
    const size_t jaw = size_t(arkit_shape_index("jawOpen")), smile = size_t(arkit_shape_index("mouthSmileLeft"));
    EXPECT_TRUE(back.has_curve[jaw] && back.has_curve[smile]);
    ASSERT_EQ(back.samples.size(), 6u);
    for (size_t i = 0; i < back.samples.size(); ++i) {
        const double seconds = double(i) / 25;  // frame 1 + i
        EXPECT_NEAR(back.samples[i].seconds, seconds, 1e-6);
        EXPECT_NEAR(back.samples[i].weights[jaw], input_at(kJaw, seconds), 1e-6) << i;
        EXPECT_NEAR(back.samples[i].weights[smile], input_at(kSmile, seconds), 1e-6) << i;
    }
}

}  // namespace
}  // namespace kao
