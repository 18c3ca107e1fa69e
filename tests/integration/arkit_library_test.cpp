// The ARKit expression library (scenes/expressions/arkit/, tools/make-arkit-library) [S2.4, S5.2]:
// one file per ARKit blendshape name but tongueOut, made from the head model's measured shapes;
// the tool still makes the committed files; the jaw, blink and eye-look shapes carry their angles;
// the dense motion moves the skin between the feature points, on the side the name says, and keeps
// its shape on faces other than the one it was measured on.
#include "expression/expression.h"
#include "face/face_head.h"
#include "face/neutral_input.h"
#include "io/face_file.h"
#include "io/expression_file.h"
#include "io/head_model_file.h"
#include "support/model_points.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <filesystem>
#include <fstream>
#include <set>

namespace kao {
namespace {

namespace fs = std::filesystem;
const fs::path kLibrary = fs::path(KAO_SOURCE_DIR) / "scenes/expressions/arkit";

// ARKit's 52 names (ARFaceAnchor.BlendShapeLocation), tongueOut last.
const char* const kArkitNames[] = {
    "browDownLeft", "browDownRight", "browInnerUp", "browOuterUpLeft", "browOuterUpRight", "cheekPuff",
    "cheekSquintLeft", "cheekSquintRight", "eyeBlinkLeft", "eyeBlinkRight", "eyeLookDownLeft", "eyeLookDownRight",
    "eyeLookInLeft", "eyeLookInRight", "eyeLookOutLeft", "eyeLookOutRight", "eyeLookUpLeft", "eyeLookUpRight",
    "eyeSquintLeft", "eyeSquintRight", "eyeWideLeft", "eyeWideRight", "jawForward", "jawLeft", "jawOpen", "jawRight",
    "mouthClose", "mouthDimpleLeft", "mouthDimpleRight", "mouthFrownLeft", "mouthFrownRight", "mouthFunnel", "mouthLeft",
    "mouthLowerDownLeft", "mouthLowerDownRight", "mouthPressLeft", "mouthPressRight", "mouthPucker", "mouthRight",
    "mouthRollLower", "mouthRollUpper", "mouthShrugLower", "mouthShrugUpper", "mouthSmileLeft", "mouthSmileRight",
    "mouthStretchLeft", "mouthStretchRight", "mouthUpperUpLeft", "mouthUpperUpRight", "noseSneerLeft", "noseSneerRight",
    "tongueOut"};

TEST(ArkitLibrary, EveryArkitNameButTongueOutHasItsFileAndTheToolMakesThemAgain) {
    std::set<std::string> files;
    for (const fs::directory_entry& e : fs::directory_iterator(kLibrary))
        if (e.path().extension() == ".json") files.insert(e.path().stem().string());
    std::set<std::string> expected(std::begin(kArkitNames), std::end(kArkitNames));
    expected.erase("tongueOut");  // the model has no tongue shape, kao's faces no tongue
    EXPECT_EQ(files, expected);
    const test::ScratchDir dir("arkit_library");
    const auto run = test::run_tool(KAO_ARKIT_LIBRARY_BINARY, "--out " + (dir / "arkit").string(), dir);
    ASSERT_EQ(run.code, 0) << run.err;
    for (const char* name : {"mouthSmileLeft", "jawOpen", "eyeBlinkRight"}) {
        const Expression made = load_expression_file((dir / "arkit" / (std::string(name) + ".json")).string());
        const Expression committed = load_expression_file((kLibrary / (std::string(name) + ".json")).string());
        ASSERT_EQ(made.controls.size(), committed.controls.size()) << name;
        for (const auto& [ij, abc] : committed.controls)
            EXPECT_LT((made.controls.at(ij) - abc).length(), 1e-5 * (abc.length() + 1e-3)) << name;
        EXPECT_EQ(made.pose.jaw_deg, committed.pose.jaw_deg) << name;
    }
}

TEST(ArkitLibrary, TheJawBlinksAndEyeLooksCarryTheirAngles) {
    auto load = [](const std::string& name) { return load_expression_file((kLibrary / (name + ".json")).string()); };
    EXPECT_GT(load("jawOpen").pose.jaw_deg, 10.0);
    EXPECT_EQ(load("mouthSmileLeft").pose.jaw_deg, 0.0);
    const Expression blink = load("eyeBlinkLeft");
    EXPECT_LT(blink.pose.upper_lid_deg[0], -20.0);  // the subject's left eye closes
    EXPECT_EQ(blink.pose.upper_lid_deg[1], 0.0);
    EXPECT_GT(load("eyeLookOutLeft").pose.eye_yaw_deg[0], 0.0);  // toward +X, the subject's left
    EXPECT_LT(load("eyeLookInLeft").pose.eye_yaw_deg[0], 0.0);
    EXPECT_GT(load("eyeLookUpRight").pose.eye_pitch_deg[1], 0.0);
    EXPECT_EQ(load("eyeLookUpRight").pose.eye_pitch_deg[0], 0.0);
}

// On the model's own neutral head: mouthSmileLeft raises the subject's left mouth corner and
// moves the cheek beside it (dense motion, no feature point listed), far more than the right.
TEST(ArkitLibrary, ALeftSmileMovesTheLeftCornerAndCheek) {
    FaceBuildInput in(test::model_neutral_points());
    in.head = fit_face_head(*shared_head_model(), in.points, in.params);
    const FaceSurface neutral = build_face_surface(in);
    const Expression smile = load_expression_file((kLibrary / "mouthSmileLeft.json").string());
    EXPECT_TRUE(smile.points.empty());
    EXPECT_GT(smile.controls.size(), 500u);
    const FaceSurface posed = build_face_surface(posed_input(in, neutral, {{&smile, 1.0}}));
    auto moved = [&](const char* name) { return posed.landmark_point(name, true) - neutral.landmark_point(name, true); };
    const double w = neutral.face_width;
    EXPECT_GT(moved("ch_l").y, 0.04 * w);  // up
    EXPECT_GT(moved("ch_l").length(), 3 * moved("ch_r").length());
    EXPECT_GT(moved("cph_l").length(), 0.01 * w);  // the lip beside the corner follows
    for (const FeatureFit& f : posed.fits) EXPECT_LT(f.residual, 1e-9 * w) << f.name;  // through every posed point
}

// The largest difference between the dense motions of neighbouring control points along u, over
// the face width: how sharply the motion changes across the grid.
double steepest_step(const FaceSurface& face, const Expression& e) {
    const std::vector<Vec3d> m = skin_motion(face, {{&e, 1.0}});
    const int nu = face.fine_photographed.nu(), nw = face.fine_photographed.nw();
    double steepest = 0;
    for (int j = 0; j < nw; ++j)
        for (int i = 0; i < nu; ++i)
            steepest = std::max(steepest, (m[size_t((i + 1) % nu + nu * j)] - m[size_t(i + nu * j)]).length());
    return steepest / face.face_width;
}

// Transfer [S5.2]: decoded on the demo face and on a test head, the measured mouth shapes change
// from control point to control point no more sharply than on the face they were measured on.
// Frames taken from the skin's own derivatives turned by up to 80 degrees between neighbours at
// the lips' corners, and mouthSmileLeft stepped 0.087 face widths there on the demo face (against
// 0.011 on the authoring face): the skin folded.
TEST(ArkitLibrary, TheMouthShapesKeepTheirSmoothnessOnOtherFaces) {
    FaceBuildInput in(test::model_neutral_points());
    in.head = fit_face_head(*shared_head_model(), in.points, in.params);
    const FaceSurface authoring = build_face_surface(in);
    for (const char* face : {"scenes/faces/lee/face.json", "scenes/faces/test-heads/broad/face.json"}) {
        const FaceDescription d = load_face_file((fs::path(KAO_SOURCE_DIR) / face).string());
        const PhotoReconstruction rec = reconstruct_points(d.photos, d.path);
        const FaceSurface other = build_face_surface(neutral_input(d, rec, face_head(d, rec)));
        for (const char* name : {"mouthSmileLeft", "mouthPucker", "mouthFunnel", "jawOpen"}) {
            const Expression e = load_expression_file((kLibrary / (std::string(name) + ".json")).string());
            EXPECT_LT(steepest_step(other, e), 1.25 * steepest_step(authoring, e)) << face << ", " << name;
        }
    }
}

}  // namespace
}  // namespace kao
