// An animated face in a shot [S5.3]: the demo shot blinks, looks at the camera and speaks; every
// frame is rebuilt from its weights; bad animation input is one clear message naming the place.
#include "base/error.h"
#include "face/face_layout.h"
#include "io/shot_file.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <fstream>

namespace kao {
namespace {

const std::string kDemo = std::string(KAO_SOURCE_DIR) + "/scenes/demo/face.json";

double lid_gap(const FaceSurface& f, const std::string& side) {
    return f.landmark_point("ps_" + side).y - f.landmark_point("pi_" + side).y;
}

TEST(AnimatedShot, TheDemoBlinksLooksAtTheCameraAndSpeaks) {
    const Shot shot = load_shot(kDemo);
    ASSERT_EQ(shot.faces.size(), 1u);
    const FaceInstance& face = shot.faces[0];
    ASSERT_TRUE(face.animation);
    const FaceSurface open = *face_at(face, shot.camera, 20), shut = *face_at(face, shot.camera, 13);
    for (const std::string s : {"l", "r"}) EXPECT_LT(lid_gap(shut, s), 0.1 * lid_gap(open, s)) << s;
    // The gaze: each eyeball's axis points at the camera (face at the origin, unscaled).
    const double frame = 30;
    const FaceSurface f = *face_at(face, shot.camera, frame);
    const Vec3d cam = transform_point(shot.camera.at(frame).camera_to_world, Vec3d(0.0));
    for (const Eyeball& e : f.eyes) EXPECT_GT(e.forward.dot((cam - e.center).normalized()), 0.9999) << e.side;
    // Speaking: the "a" at frame 45 opens the mouth; the closure at 34 shuts it.
    const Vec2d sto = face_layout().node.at("sto");
    auto mouth = [&](double fr) {
        const FaceSurface m = *face_at(face, shot.camera, fr);
        return m.evaluate(sto.x, sto.y, false).y - m.evaluate(sto.x, sto.y, true).y;
    };
    EXPECT_GT(mouth(45), 10 * std::max(mouth(34), 1e-6));
}

TEST(AnimatedShot, FramesRenderTheSameAloneOrInARange) {
    const test::ScratchDir dir("kao_anim_render");
    const std::string common = "render " + kDemo + " --samples 1 --out " + (dir / "a.####.exr").string();
    ASSERT_EQ(test::run_tool(KAO_BINARY, common + " --frames 12-13", dir).code, 0);
    std::filesystem::rename(dir / "a.0013.exr", dir / "range.exr");
    ASSERT_EQ(test::run_tool(KAO_BINARY, common + " --frames 13", dir).code, 0);
    const test::ToolRun diff = test::run_tool("idiff", "-q " + (dir / "range.exr").string() + " " + (dir / "a.0013.exr").string(), dir);
    EXPECT_EQ(diff.code, 0) << diff.out << diff.err;
    // And the blink changes the picture.
    const test::ToolRun other = test::run_tool("idiff", "-q " + (dir / "a.0012.exr").string() + " " + (dir / "a.0013.exr").string(), dir);
    EXPECT_NE(other.code, 0);
}

// The demo shot with its face entry changed by `edit`, loaded: the error message.
template <class Edit>
std::string error_of(const test::ScratchDir& dir, const Edit& edit) {
    nlohmann::json shot;
    std::ifstream(kDemo) >> shot;
    shot["faces"][0]["face"] = std::string(KAO_SOURCE_DIR) + "/scenes/faces/lee/face.json";
    shot["faces"][0]["expressions"] = std::string(KAO_SOURCE_DIR) + "/scenes/expressions";
    edit(shot["faces"][0]);
    std::ofstream(dir / "shot.json") << shot.dump();
    try {
        load_shot((dir / "shot.json").string());
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

TEST(AnimatedShot, BadAnimationInputNamesThePlace) {
    const test::ScratchDir dir("kao_anim_bad");
    std::string e = error_of(dir, [](nlohmann::json& f) { f["keys"][1]["frame"] = 0; });
    EXPECT_NE(e.find("/faces/0/keys/1/frame"), std::string::npos) << e;
    EXPECT_NE(e.find("out of order"), std::string::npos) << e;
    e = error_of(dir, [](nlohmann::json& f) { f["keys"][0]["weights"]["grin"] = 1; });
    EXPECT_NE(e.find("unknown expression \"grin\""), std::string::npos) << e;
    EXPECT_NE(e.find("/faces/0/keys/0/weights/grin"), std::string::npos) << e;
    e = error_of(dir, [](nlohmann::json& f) { f["speech"][0]["viseme"] = "q"; });
    EXPECT_NE(e.find("unknown viseme \"q\""), std::string::npos) << e;
    e = error_of(dir, [](nlohmann::json& f) { f["keys"][0]["weights"]["smile"] = "half"; });
    EXPECT_NE(e.find("/faces/0/keys/0/weights/smile"), std::string::npos) << e;
    e = error_of(dir, [](nlohmann::json& f) { f["gaze"][0]["target"] = "moon"; });
    EXPECT_NE(e.find("/faces/0/gaze/0/target"), std::string::npos) << e;
}

}  // namespace
}  // namespace kao
