// The vendored head model (scenes/head-model, ICT Face Model Light, MIT): it loads whole, its
// landmark table covers every kao landmark, its chart leaves the ears out, it is the GLB of the
// shared data unchanged, and a missing or damaged file is an InputError naming it.
#include "base/error.h"
#include "face/landmarks.h"
#include "io/head_model_file.h"
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace kao {
namespace {

namespace fs = std::filesystem;

const HeadModel& model() { return *shared_head_model(); }

TEST(HeadModelFile, LoadsTheModelWithItsModesShapesLandmarksAndChart) {
    const HeadModel& m = model();
    EXPECT_EQ(m.vertex_count, 11248);
    EXPECT_EQ(m.identity.cols(), 100);
    EXPECT_EQ(m.expression.cols(), 53);
    EXPECT_GE(m.expression_index("eyeBlink_L"), 0);
    EXPECT_GE(m.expression_index("mouthSmile_R"), 0);
    EXPECT_EQ(m.triangles.size(), 22288u);
    for (const Landmark& l : landmark_table()) EXPECT_TRUE(m.landmarks.count(l.name)) << l.name;
    // eyeBlink_L moves the subject's left (+X) lid: the model's frame is kao's.
    const int blink = m.expression_index("eyeBlink_L");
    double left = 0, right = 0;
    for (int v = 0; v < m.vertex_count; ++v) {
        const double d = std::abs(double(m.expression(3 * v + 1, blink)));
        (m.neutral[3 * v] > 0 ? left : right) += d;
    }
    EXPECT_GT(left, 10 * right);
    size_t charted = 0;
    for (int v = 0; v < m.vertex_count; ++v) charted += m.charted[size_t(v)] != 0;
    EXPECT_GT(charted, 7500u);
    for (int v = 6706; v < 8168; ++v) EXPECT_FALSE(m.charted[size_t(v)]) << "ear vertex " << v;
}

// The chart leaves out the narrow face's inner sheets (the lips' inner faces, the nostrils, the
// lids' margins; tools/make-head-chart, step 5): no triangle of the face (vertices 0-6705) left in
// it is turned over in (u, w). The chart before had 1664 such triangles, and the net fitted through
// both sheets at once had a notch by each nose wing and a cleft in the lips [issue 27].
TEST(HeadModelFile, TheChartTurnsNoTriangleOfTheFaceOver) {
    const HeadModel& m = model();
    int face = 0, folded = 0;
    for (const auto& t : m.triangles) {
        if (t[0] >= 6706 || t[1] >= 6706 || t[2] >= 6706) continue;
        if (!m.charted[size_t(t[0])] || !m.charted[size_t(t[1])] || !m.charted[size_t(t[2])]) continue;
        const Vec2d a = m.chart[size_t(t[0])];
        Vec2d b = m.chart[size_t(t[1])], c = m.chart[size_t(t[2])];
        b.x -= std::round(b.x - a.x);
        c.x -= std::round(c.x - a.x);
        ++face;
        // Counter-clockwise seen from outside is clockwise in (u, w): u runs left, w down.
        folded += (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) >= 0;
    }
    EXPECT_GT(face, 9000);
    EXPECT_EQ(folded, 0);
}

// The vendored GLB is the shared data's, byte for byte (so the loaded shapes are the GLB's).
TEST(HeadModelFile, IsTheSharedModelUnchanged) {
    const fs::path shared = fs::path(KAO_SOURCE_DIR) / "../shared/data/ict-face-model/ict-face-light.glb";
    if (!fs::exists(shared)) GTEST_SKIP() << "no shared data beside the checkout";
    auto bytes = [](const fs::path& p) {
        std::ifstream f(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(f), {});
    };
    EXPECT_TRUE(bytes(shared) == bytes(fs::path(KAO_SOURCE_DIR) / "scenes/head-model/ict-face-light.glb"));
}

// The identity modes are at one standard deviation: mode 0 carries the most, and they shrink.
TEST(HeadModelFile, IdentityModesShrinkWithTheirIndex) {
    const HeadModel& m = model();
    EXPECT_GT(m.identity.col(0).norm(), m.identity.col(10).norm());
    EXPECT_GT(m.identity.col(10).norm(), m.identity.col(99).norm());
}

TEST(HeadModelFile, AMissingModelIsAnInputErrorNamingIt) {
    try {
        load_head_model("/nonexistent/head-model");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/head-model/ict-face-light.glb"), std::string::npos) << e.what();
    }
}

TEST(HeadModelFile, ADamagedChartNamesTheFileAndThePlace) {
    const fs::path dir = fs::temp_directory_path() / ("kao_head_model_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path src = fs::path(KAO_SOURCE_DIR) / "scenes/head-model";
    fs::create_symlink(src / "ict-face-light.glb", dir / "ict-face-light.glb");
    fs::copy_file(src / "kao-landmarks.json", dir / "kao-landmarks.json");
    std::ofstream(dir / "kao-chart.json") << "{\"kao_head_chart\": 1, \"uw\": [[0.5, 2.0]]}";
    try {
        load_head_model(dir.string());
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("kao-chart.json"), std::string::npos) << what;
        EXPECT_NE(what.find("/uw"), std::string::npos) << what;
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace kao
