// The test heads of scenes/faces/test-heads/ (issues 12 and 27): the CC BY 3.0 demo scan deformed
// by the smooth fields their deformation.json files name, and identities of the head model their
// identity.json files give (shapes from elsewhere than the demo scan). Each is regenerated here by
// tools/make-test-head (its mesh is not committed), its committed landmarks compared with the
// regenerated ones (so the committed photos are the tool's), then `kao build` of its committed
// face file is measured against its regenerated mesh. Its distances to its mesh must be at most
// 1.5 times the demo face's measured in the same run (issue 12: the ratio is the contract, not the
// numbers, which a better head model will lower for every face alike); its outlines, like the
// demo face's, at most a hundredth of the face width off each photo's silhouette (issue 12's
// silhouette target; a ratio there tightened whenever the demo's neck improved alone).
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using kao::test::run_tool;
using kao::test::ScratchDir;

const std::string kSource = KAO_SOURCE_DIR;
const char* const kFigures[] = {"reference_mean_distance", "reference_p95_distance"};
const char* const kOutlineFigures[] = {"front_outline_p95", "side_outline_p95"};
constexpr double kOutlineTarget = 0.01;  // of the face width

std::vector<fs::path> test_heads() {
    std::vector<fs::path> heads;
    for (const auto& e : fs::directory_iterator(kSource + "/scenes/faces/test-heads"))
        if (fs::exists(e.path() / "deformation.json") || fs::exists(e.path() / "identity.json")) heads.push_back(e.path());
    std::sort(heads.begin(), heads.end());
    return heads;
}

nlohmann::json read_json(const fs::path& p) {
    nlohmann::json j;
    std::ifstream(p) >> j;
    return j;
}

// `kao build FACE --reference-mesh MESH --report`: the report.
nlohmann::json build_report(const std::string& face, const fs::path& mesh, const ScratchDir& dir) {
    const fs::path report = dir / "report.json";
    const auto run = run_tool(KAO_BINARY, "build " + face + " --reference-mesh " + mesh.string() + " --report " + report.string(), dir);
    EXPECT_EQ(run.code, 0) << face << "\n" << run.err;
    return read_json(report);
}

TEST(TestHeads, EachIsWithinOneAndAHalfTimesTheDemoFacesFigures) {
    ScratchDir dir("test_heads");
    const nlohmann::json demo = build_report(kSource + "/scenes/faces/lee/face.json",
                                             kSource + "/scenes/faces/lee/scan/LeePerrySmith.glb", dir);
    const nlohmann::json scan_landmarks = read_json(kSource + "/scenes/faces/lee/landmarks-3d.json");
    const std::vector<fs::path> heads = test_heads();
    ASSERT_GE(heads.size(), 2u);
    for (const fs::path& head : heads) {
        const std::string name = head.filename().string();
        const fs::path mesh = dir / (name + ".glb"), landmarks = dir / (name + "-landmarks.json");
        const auto made = run_tool(kSource + "/tools/make-test-head",
                                   head.string() + " --glb-out " + mesh.string() + " --landmarks-out " + landmarks.string(), dir);
        ASSERT_EQ(made.code, 0) << name << "\n" << made.err;
        // The committed landmarks (and so the committed photos) are what the tool makes today.
        const nlohmann::json committed = read_json(head / "landmarks-3d.json"), regenerated = read_json(landmarks);
        ASSERT_EQ(committed.size(), regenerated.size()) << name;
        for (const auto& [point, xyz] : committed.items())
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(xyz[k].get<double>(), regenerated[point][k].get<double>(), 2e-5) << name << " " << point;
        // A different head: some landmark is more than a hundredth of the head's height from the scan's.
        double moved = 0;
        for (const auto& [point, xyz] : scan_landmarks.items())
            for (int k = 0; k < 3; ++k) moved = std::max(moved, std::abs(xyz[k].get<double>() - committed[point][k].get<double>()));
        EXPECT_GT(moved, 0.045) << name;
        const nlohmann::json r = build_report((head / "face.json").string(), mesh, dir);
        for (const char* figure : kFigures) {
            ASSERT_TRUE(r.contains(figure) && demo.contains(figure)) << figure;
            EXPECT_GT(demo[figure].get<double>(), 0.0) << figure;
            EXPECT_LE(r[figure].get<double>(), 1.5 * demo[figure].get<double>())
                << name << " " << figure << ": " << r[figure] << " against the demo face's " << demo[figure];
        }
        for (const char* figure : kOutlineFigures) {
            ASSERT_TRUE(r.contains(figure)) << figure;
            EXPECT_GT(r[figure].get<double>(), 0.0) << figure;
            EXPECT_LE(r[figure].get<double>(), kOutlineTarget) << name << " " << figure;
        }
    }
}

// Writes `text` as DIR/bad/FILE and expects make-test-head to refuse it with exit 2, naming `expected`.
void expect_refused(const ScratchDir& dir, const std::string& file, const std::string& text, const std::string& expected) {
    fs::create_directories(dir / "bad");
    std::ofstream(dir / "bad" / file) << text;
    const auto run = run_tool(kSource + "/tools/make-test-head", (dir / "bad").string(), dir);
    EXPECT_EQ(run.code, 2) << file << ": " << text;
    EXPECT_NE(run.err.find(expected), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(dir / "bad" / "bad.glb"));
}

TEST(TestHeads, ABadDeformationFileIsExitTwoNamingTheKey) {
    ScratchDir dir("test_head_bad");
    expect_refused(dir, "deformation.json", R"({"name": "bad", "nose_sise": 1.2})",
                   "deformation.json: /nose_sise: unknown parameter");
    expect_refused(dir, "deformation.json", R"({"face_length": 2})", "/face_length: expected a number in [0.8, 1.25], got 2");
}

TEST(TestHeads, ABadIdentityFileIsExitTwoNamingTheKey) {
    ScratchDir dir("test_head_bad_identity");
    expect_refused(dir, "identity.json", R"({"name": "bad", "identity": [0.5, 1.0]})",
                   "identity.json: /identity: expected 100 coefficients");
    const std::vector<double> c(100, 0.0);
    expect_refused(dir, "identity.json", nlohmann::json{{"identity", c}, {"expression", {{"eyeBlink_X", 1}}}}.dump(),
                   "/expression/eyeBlink_X: not an expression shape of the head model");
}

}  // namespace
