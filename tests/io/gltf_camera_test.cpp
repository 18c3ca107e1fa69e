// glTF cameras in shots: the lens becomes a film camera whose rendered vertical field of view is
// the file's yfov; an animated node chain (CUBICSPLINE, LINEAR and STEP channels on the camera and
// its parent) gives the expected camera at key, in-between and fractional frames; each kind of
// bad file is one InputError naming the glTF file and the place in it.
#include "io/shot_file.h"
#include "support/camera_checks.h"
#include "support/gltf_builder.h"
#include "support/shot_json.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

double radians(double deg) { return deg * kPi / 180.0; }

// A parent "Rig" (scale 2) over the camera node "Camera" (5 units along +Z) and its lens.
test::GltfBuilder rig(double yfov_deg = 40.0) {
    test::GltfBuilder b;
    b.doc["nodes"] = json::array({{{"name", "Rig"}, {"scale", {2, 2, 2}}, {"children", {1}}},
                                  {{"name", "Camera"}, {"camera", 0}, {"translation", {0, 0, 5}}}});
    b.doc["cameras"] = json::array({{{"type", "perspective"},
                                     {"perspective", {{"yfov", radians(yfov_deg)}, {"znear", 0.1}, {"aspectRatio", 16.0 / 9.0}}}}});
    b.doc["scenes"] = json::array({{{"nodes", {0}}}});
    b.doc["scene"] = 0;
    return b;
}

// The rig animated: the Rig's x = t^3 (CUBICSPLINE with the exact tangents 3t^2, keys at 0, 1,
// 3 s), the camera pans 0 -> 90° about Y over the first second (LINEAR quaternions) and steps
// from z = 5 to z = 6 at 1 s (STEP).
test::GltfBuilder animated_rig() {
    test::GltfBuilder b = rig();
    std::vector<float> cubic;
    for (float t : {0.0f, 1.0f, 3.0f}) cubic.insert(cubic.end(), {3 * t * t, 0, 0, t * t * t, 0, 0, 3 * t * t, 0, 0});
    const float h = float(std::sqrt(0.5));
    const int times3 = b.floats({0, 1, 3}, "SCALAR"), times2 = b.floats({0, 1}, "SCALAR");
    const int x = b.floats(cubic, "VEC3"), pan = b.floats({0, 0, 0, 1, 0, h, 0, h}, "VEC4");
    const int z = b.floats({0, 0, 5, 0, 0, 6}, "VEC3");
    b.doc["animations"] = json::array(
        {{{"name", "solve"},
          {"samplers", json::array({{{"input", times3}, {"output", x}, {"interpolation", "CUBICSPLINE"}},
                                    {{"input", times2}, {"output", pan}},
                                    {{"input", times2}, {"output", z}, {"interpolation", "STEP"}}})},
          {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}},
                                    {{"sampler", 1}, {"target", {{"node", 1}, {"path", "rotation"}}}},
                                    {{"sampler", 2}, {"target", {{"node", 1}, {"path", "translation"}}}}})}}});
    return b;
}

// A shot 320x180 at 25 fps, frames 1001-1100, whose camera is `camera` with the file written
// beside the shot as `name`.glb.
std::string shot_with(const std::string& name, const test::GltfBuilder& b, json camera) {
    test::write_bytes((test::shot_test_folder() / (name + ".glb")).string(), b.glb());
    json shot = test::minimal_shot();
    shot["frames"] = {1001, 1100};
    camera["gltf"] = name + ".glb";
    shot["camera"] = camera;
    return test::write_shot(name, shot);
}

std::string glb_path(const std::string& name) { return (test::shot_test_folder() / (name + ".glb")).string(); }

TEST(GltfCamera, YfovBecomesAFocalLengthWithTheSameVerticalFieldOfView) {
    const double aspect = 320.0 / 180.0;
    const Shot plain = load_shot(shot_with("lens", rig(40), json::object()));
    const CameraState s = plain.camera.at(1001);
    EXPECT_NEAR(s.filmback_w_mm, 36, 1e-12);
    EXPECT_NEAR(s.filmback_h_mm, 36 / aspect, 1e-12);  // a 36 mm back of the format's aspect
    EXPECT_NEAR(s.focal_mm, (36 / aspect) / (2 * std::tan(radians(20))), 1e-9);
    EXPECT_NEAR(s.focal_mm, 27.8182, 1e-4);
    EXPECT_NEAR(test::rendered_vertical_fov_deg(s, plain.format), 40, 1e-4);

    // A given filmback keeps its width as the fit axis; the vertical field of view stays yfov.
    const Shot given = load_shot(shot_with("lens_back", rig(40), {{"filmback_mm", {24.576, 18.672}}}));
    const CameraState g = given.camera.at(1001);
    EXPECT_DOUBLE_EQ(g.filmback_w_mm, 24.576);
    EXPECT_DOUBLE_EQ(g.filmback_h_mm, 18.672);
    EXPECT_NEAR(g.focal_mm, (24.576 / aspect) / (2 * std::tan(radians(20))), 1e-9);
    EXPECT_NEAR(test::rendered_vertical_fov_deg(g, given.format), 40, 1e-4);
}

TEST(GltfCamera, TheAnimatedChainGivesTheCameraAtEveryShotTime) {
    const Shot shot = load_shot(shot_with("animated", animated_rig(), {{"node", "Camera"}}));
    // Frame 1001 is time 0 (the shot's first frame); keys at 1001, 1026 (1 s) and 1076 (3 s).
    for (const double frame : {1001.0, 1007.0, 1013.5, 1025.75, 1026.0, 1038.5, 1090.0}) {
        const double t = (frame - 1001) / 25.0;
        const double x = std::pow(std::min(t, 3.0), 3), z = t < 1 ? 5 : 6, pan = radians(90 * std::min(t, 1.0));
        const Mat4d& m = shot.camera.at(frame).camera_to_world;
        const Vec3d eye(m[3][0], m[3][1], m[3][2]);
        EXPECT_LT((eye - Vec3d(x, 0, 2 * z)).length(), 1e-6) << "frame " << frame;
        const Vec3d forward = transform_direction(m, Vec3d(0, 0, -1)), up = transform_direction(m, Vec3d(0, 1, 0));
        EXPECT_LT((forward - Vec3d(-std::sin(pan), 0, -std::cos(pan))).length(), 1e-6) << "frame " << frame;
        EXPECT_LT((up - Vec3d(0, 1, 0)).length(), 1e-6) << "frame " << frame;
    }
    // start_frame moves time 0.
    const Shot later = load_shot(shot_with("animated_start", animated_rig(), {{"start_frame", 1011}}));
    EXPECT_NEAR(later.camera.at(1011 + 12.5).camera_to_world[3][0], 0.125, 1e-6);
    EXPECT_NEAR(later.camera.at(1001).camera_to_world[3][0], 0.0, 1e-12);  // held before time 0
}

TEST(GltfCamera, AMissingOrWrongCameraNodeNamesTheFileAndTheNode) {
    std::string m = test::load_error_in(shot_with("no_node", rig(), {{"node", "Camra"}}), glb_path("no_node"), "/nodes");
    EXPECT_NE(m.find("no node named \"Camra\""), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean \"Camera\"?"), std::string::npos) << m;

    m = test::load_error_in(shot_with("not_camera", rig(), {{"node", "Rig"}}), glb_path("not_camera"), "/nodes/0");
    EXPECT_NE(m.find("node \"Rig\" (/nodes/0) has no camera"), std::string::npos) << m;

    test::GltfBuilder two = rig();
    two.doc["nodes"][0]["camera"] = 0;
    m = test::load_error_in(shot_with("two_cameras", two, json::object()), glb_path("two_cameras"), "/nodes");
    EXPECT_NE(m.find("2 camera nodes (\"Rig\", \"Camera\"): name one"), std::string::npos) << m;

    test::GltfBuilder ortho = rig();
    ortho.doc["cameras"][0] = {{"type", "orthographic"},
                               {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 100}}}};
    m = test::load_error_in(shot_with("ortho", ortho, json::object()), glb_path("ortho"), "/cameras/0/type");
    EXPECT_NE(m.find("expected \"perspective\" for the camera of node \"Camera\" (/nodes/1), got \"orthographic\""),
              std::string::npos) << m;

    test::GltfBuilder square = rig();
    square.doc["cameras"][0]["perspective"]["aspectRatio"] = 4.0 / 3.0;
    m = test::load_error_in(shot_with("aspect", square, json::object()), glb_path("aspect"),
                            "/cameras/0/perspective/aspectRatio");
    EXPECT_NE(m.find("aspect ratio is 1.33333, the shot's format (320x180, pixel aspect 1) is 1.77778"),
              std::string::npos) << m;
}

// Issue 16: the message leads back from the glTF's place to the shot's that names the file.
TEST(GltfCamera, AnUnusableCameraNamesTheShotsPlaceBesideTheGltfPointer) {
    test::GltfBuilder ortho = rig();
    ortho.doc["cameras"][0] = {{"type", "orthographic"},
                               {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 100}}}};
    const std::string shot = shot_with("ortho_named", ortho, json::object());
    std::string m = test::load_error_in(shot, glb_path("ortho_named"), "/cameras/0/type");
    EXPECT_NE(m.find("(the camera file of " + shot + ": /camera/gltf)"), std::string::npos) << m;

    test::GltfBuilder square = rig();
    square.doc["cameras"][0]["perspective"]["aspectRatio"] = 4.0 / 3.0;
    const std::string aspect = shot_with("aspect_named", square, json::object());
    m = test::load_error_in(aspect, glb_path("aspect_named"), "/cameras/0/perspective/aspectRatio");
    EXPECT_NE(m.find("(the camera file of " + aspect + ": /camera/gltf)"), std::string::npos) << m;
}

TEST(GltfCamera, BadAnimationDataNamesTheFileAndThePlace) {
    test::GltfBuilder matrix = animated_rig();
    matrix.doc["nodes"][1].erase("translation");
    matrix.doc["nodes"][1]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1};
    std::string m = test::load_error_in(shot_with("matrix", matrix, json::object()), glb_path("matrix"), "/nodes/1/matrix");
    EXPECT_NE(m.find("node \"Camera\" (/nodes/1) is given by a \"matrix\", but /animations/0/channels/1 animates its rotation"),
              std::string::npos) << m;

    test::GltfBuilder no_sampler = animated_rig();
    no_sampler.doc["animations"][0]["channels"][1]["sampler"] = 7;
    m = test::load_error_in(shot_with("no_sampler", no_sampler, json::object()), glb_path("no_sampler"),
                            "/animations/0/channels/1/sampler");
    EXPECT_NE(m.find("missing sampler: sampler 7 does not exist (the animation has 3)"), std::string::npos) << m;

    test::GltfBuilder no_accessor = animated_rig();
    no_accessor.doc["animations"][0]["samplers"][1]["output"] = 42;
    m = test::load_error_in(shot_with("no_accessor", no_accessor, json::object()), glb_path("no_accessor"),
                            "/animations/0/samplers/1/output");
    EXPECT_NE(m.find("missing accessor: accessor 42 does not exist"), std::string::npos) << m;

    test::GltfBuilder short_output = animated_rig();
    short_output.doc["accessors"][3]["count"] = 1;  // the pan's quaternions: one for two times
    m = test::load_error_in(shot_with("short_output", short_output, json::object()), glb_path("short_output"), "/accessors/3");
    EXPECT_NE(m.find("1 value for 2 key times: expected 2"), std::string::npos) << m;

    test::GltfBuilder meshopt = animated_rig();
    meshopt.doc["extensionsUsed"] = {"EXT_meshopt_compression"};
    meshopt.doc["extensionsRequired"] = {"EXT_meshopt_compression"};
    m = test::load_error_in(shot_with("meshopt", meshopt, json::object()), glb_path("meshopt"), "/extensionsRequired/0");
    EXPECT_NE(m.find("requires the extension \"EXT_meshopt_compression\""), std::string::npos) << m;
}

TEST(GltfCamera, ATruncatedGlbSaysSo) {
    const std::string shot = shot_with("truncated", animated_rig(), json::object());
    std::vector<unsigned char> bytes = animated_rig().glb();
    bytes.resize(bytes.size() * 2 / 3);
    test::write_bytes(glb_path("truncated"), bytes);
    const std::string m = test::load_error_in(shot, glb_path("truncated"), "");
    EXPECT_NE(m.find("truncated GLB: the header declares " + std::to_string(animated_rig().glb().size()) + " bytes"),
              std::string::npos) << m;
}

}  // namespace
}  // namespace kao
