// Capture takes in shots: a Live Link Face take on the demo face, matched by timecode, gives its
// weights at fractional frames with the shot's keys added on top, turns the face and its
// eyeballs about the neck and turns the eyes by its eye curves (its eyeLook* weights then move
// only the skin); a glTF take's seconds start at
// the first frame. A take that misses the shot's frames or shutter, a shot without a timecode,
// an expression file a curve wants and a bad cell in the CSV are each one message at the take.
#include "base/error.h"
#include "io/shot_file.h"
#include "support/gltf_builder.h"
#include "support/live_link_csv.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace kao {
namespace {

using nlohmann::json;

// Row k of the take (at 60 fps from 01:00:00:00): jawOpen zigzags so that only interpolation
// between the two neighbouring rows gives the value between them.
double jaw_row(int k) { return k % 2 ? 0.5 : 0.1; }
constexpr int kRows = 13;  // 01:00:00:00 to 01:00:00:12: 0.2 s
constexpr double kHeadYaw = -0.1, kLeftEyeYaw = -0.02;  // 18 and 3.6 degrees toward the subject's left
constexpr double kLookOutLeft = 0.4;  // the tracker's eyeLookOutLeft beside that eye yaw

std::string take_text() {
    std::string s = test::live_link_header() + "\n";
    for (int k = 0; k < kRows; ++k) {
        char tc[16];
        std::snprintf(tc, sizeof tc, "01:00:00:%02d", k);
        s += test::live_link_row(tc, {{"JawOpen", jaw_row(k)}, {"HeadYaw", kHeadYaw}, {"LeftEyeYaw", kLeftEyeYaw},
                                         {"EyeLookOutLeft", kLookOutLeft}}) + "\n";
    }
    return s;
}

// The demo face at the origin over frames 1-5 at 25 fps (0.16 s) from 01:00:00:00, its take
// take.csv in `dir` with the arkit/ expressions beside it.
json take_shot(const test::ScratchDir& dir) {
    std::ofstream(dir / "take.csv") << take_text();
    test::write_arkit_expressions(dir.path);
    json face = {{"id", "lee"},
                 {"face", std::string(KAO_SOURCE_DIR) + "/scenes/faces/lee/face.json"},
                 {"expressions", dir.path.string()},
                 {"take", {{"file", "take.csv"}, {"fps", 60}}}};
    return json{{"kao_shot", 1},
                {"format", {{"width", 320}, {"height", 180}}},
                {"fps", 25},
                {"frames", {1, 5}},
                {"timecode", "01:00:00:00"},
                {"faces", json::array({face})},
                {"camera", {{"keys", {{{"frame", 1}, {"position", {0, 0, 1.5}}, {"look_at", {0, 0, 0}}}}}}}};
}

Shot load(const test::ScratchDir& dir, const json& shot) {
    std::ofstream(dir / "shot.json") << shot.dump();
    return load_shot((dir / "shot.json").string());
}

// The InputError of loading `shot`, checked to be at /faces/0/take (or below it).
std::string error_of(const test::ScratchDir& dir, const json& shot, const std::string& pointer = "/faces/0/take") {
    try {
        load(dir, shot);
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find((dir / "shot.json").string() + ": " + pointer + ": "), std::string::npos) << m;
        return m;
    }
    ADD_FAILURE() << "loaded";
    return "";
}

double yaw_deg(const Vec3d& forward) { return std::atan2(forward.x, forward.z) * 180 / kPi; }

TEST(TakeShot, WeightsAtFractionalFramesKeysOnTopHeadAndEyesTurn) {
    const test::ScratchDir dir("kao_take_shot");
    json shot = take_shot(dir);
    shot["faces"][0]["keys"] = {{{"frame", 1}, {"weights", {{"arkit/jawOpen", 0.25}}}}};
    const Shot s = load(dir, shot);
    const FaceInstance& face = s.faces[0];
    ASSERT_TRUE(face.animation && face.animation->take);
    EXPECT_EQ(face.animation->take->driven.size(), 51u);  // every curve but tongueOut
    EXPECT_EQ(face.animation->expressions.count("arkit/tongueOut"), 0u);
    // Frame 1.5 is 0.02 s into the take: row 1.2, a fifth of the way from row 1 to row 2.
    const double take_weight = jaw_row(1) + (jaw_row(2) - jaw_row(1)) * 0.2;
    EXPECT_NEAR(face.animation->weights_at(1.5).at("arkit/jawOpen"), take_weight + 0.25, 1e-9);
    EXPECT_NEAR(face.animation->weights_at(3).at("arkit/jawOpen"), jaw_row(4) + (jaw_row(5) - jaw_row(4)) * 0.8 + 0.25, 1e-9);

    // The head: 18 degrees toward the subject's left about the neck; the eyeballs go with it.
    const double frame = 2;
    const FaceSurface posed = *face_at(face, s.camera, frame);
    const WorldSurfaces world = build_world_surfaces(s, frame);
    ASSERT_EQ(world.spheres.size(), 2u);
    const Vec3d neck = face.face->neck_pivot;
    EXPECT_LT(neck.y, posed.eyes[0].center.y - 0.1);  // well below the eyes
    for (int k = 0; k < 2; ++k) {
        const Vec3d c = posed.eyes[k].center;
        const Vec3d expected = neck + rotate_about(c - neck, Vec3d(0, 1, 0), 18 * kPi / 180);
        EXPECT_LT((world.spheres[size_t(k)].center - expected).length(), 1e-9) << k;
        EXPECT_GT(world.spheres[size_t(k)].center.x, c.x + 0.01) << k;  // in front of the neck: toward +x
        EXPECT_NEAR(yaw_deg(world.spheres[size_t(k)].forward) - yaw_deg(posed.eyes[k].forward), 18, 1e-6) << k;
    }
    // The eye curves turn the eyes: the left eye turns 3.6 degrees more than the neutral's, not
    // 3.6 plus the eyeLookOutLeft expression's gaze at 0.4 (10 degrees) too; that expression
    // still moves the skin (the lids following the eye).
    ASSERT_NE(face.animation->expressions.at("arkit/eyeLookOutLeft").pose.eye_yaw_deg[0], 0.0);
    EXPECT_NEAR(face.animation->weights_at(frame).at("arkit/eyeLookOutLeft"), kLookOutLeft, 1e-9);
    EXPECT_NEAR(yaw_deg(posed.eyes[0].forward) - yaw_deg(face.face->neutral->eyes[0].forward), 3.6, 0.05);
    EXPECT_NEAR(yaw_deg(posed.eyes[1].forward) - yaw_deg(face.face->neutral->eyes[1].forward), 0.0, 0.05);
}

TEST(TakeShot, CoverageIncludesTheShutterUnlessHeld) {
    const test::ScratchDir dir("kao_take_cover");
    json shot = take_shot(dir);
    shot["frames"] = {1, 20};
    std::string m = error_of(dir, shot);
    EXPECT_NE(m.find("the take covers 01:00:00:00 to 01:00:00:12 (at 60 fps)"), std::string::npos) << m;
    EXPECT_NE(m.find("need 01:00:00:00 to 01:00:00:19 (at 25 fps)"), std::string::npos) << m;
    shot["faces"][0]["take"]["hold"] = true;
    const Shot held = load(dir, shot);
    EXPECT_NEAR(held.faces[0].animation->weights_at(20).at("arkit/jawOpen"), jaw_row(kRows - 1), 1e-12);

    shot = take_shot(dir);  // frames 1-5 lie inside, but a centred shutter opens before the first row
    shot["render"] = {{"motion_blur", {{"shutter", 0.5}}}};
    m = error_of(dir, shot);
    EXPECT_NE(m.find("need 00:59:59:24.750 to 01:00:00:04.250"), std::string::npos) << m;
    shot["render"]["motion_blur"]["position"] = "open";
    EXPECT_NO_THROW(load(dir, shot));
}

TEST(TakeShot, MistakesAreOneMessageAtTheTake) {
    const test::ScratchDir dir("kao_take_bad");
    json shot = take_shot(dir);
    shot.erase("timecode");
    EXPECT_NE(error_of(dir, shot).find("needs a \"timecode\""), std::string::npos);

    shot = take_shot(dir);
    std::filesystem::remove(dir / "arkit/mouthPucker.json");
    std::string m = error_of(dir, shot);
    EXPECT_NE(m.find((dir / "arkit/mouthPucker.json").string()), std::string::npos) << m;

    shot = take_shot(dir);
    std::string text = take_text();
    text.replace(text.find("01:00:00:03"), 11, "01:00:00:3x");
    std::ofstream(dir / "take.csv") << text;
    m = error_of(dir, shot, "/faces/0/take/file");
    EXPECT_NE(m.find("take.csv: line 5, column 1 (Timecode)"), std::string::npos) << m;
}

TEST(TakeShot, AGltfTakeStartsAtTheFirstFrame) {
    const test::ScratchDir dir("kao_take_gltf_shot");
    json shot = take_shot(dir);
    test::GltfBuilder b;
    test::add_morph_weight_take(b, {"jawOpen", "mouthSmileLeft"}, {0, 0.2f}, {0, 1, 1, 0});
    b.write_glb((dir / "take.glb").string());
    shot["faces"][0]["take"] = {{"gltf", "take.glb"}, {"animation", 0}};
    shot.erase("timecode");  // not needed: a glTF take's time 0 is the first frame
    const Shot s = load(dir, shot);
    const auto w = s.faces[0].animation->weights_at(3.5);  // 0.1 s
    EXPECT_NEAR(w.at("arkit/jawOpen"), 0.5, 1e-6);
    EXPECT_NEAR(w.at("arkit/mouthSmileLeft"), 0.5, 1e-6);
    EXPECT_EQ(w.count("arkit/jawLeft"), 0u);
    EXPECT_EQ(s.faces[0].animation->take->driven.size(), 2u);
}

}  // namespace
}  // namespace kao
