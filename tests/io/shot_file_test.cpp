// Tests for shot files: a valid shot loads with the right values, and each kind of mistake is an
// InputError naming the file, the exact JSON pointer and what was expected.
#include "io/shot_file.h"
#include "io/file_hash.h"
#include "base/error.h"
#include "support/shot_json.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <filesystem>
#include <fstream>

namespace kao {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using test::flat_patch;
using test::load_error;
using test::minimal_shot;
using test::write_shot;
using test::write_shot_text;
fs::path test_folder() { return test::shot_test_folder(); }

// --- valid shots ----------------------------------------------------------------------------

TEST(ShotFile, MinimalShotLoadsWithDefaults) {
    const std::string path = write_shot("minimal", minimal_shot());
    const Shot shot = load_shot(path);
    EXPECT_EQ(shot.path, path);
    EXPECT_EQ(shot.format.width, 320);
    EXPECT_EQ(shot.format.height, 180);
    EXPECT_EQ(shot.format.pixel_aspect, 1.0);
    EXPECT_EQ(shot.rate.numerator, 25);
    EXPECT_EQ(shot.rate.denominator, 1);
    EXPECT_EQ(shot.frame_start, 1);
    EXPECT_EQ(shot.frame_end, 10);
    EXPECT_EQ(shot.output, (test_folder() / "minimal.####.exr").lexically_normal().string());
    EXPECT_EQ(shot.settings.samples, 16);
    EXPECT_EQ(shot.settings.compression, ExrCompression::Zip);
    EXPECT_TRUE(shot.settings.aovs.z);  // Z alone by default
    EXPECT_FALSE(shot.settings.aovs.normal || shot.settings.aovs.position || shot.settings.aovs.motion ||
                 shot.settings.aovs.albedo || shot.settings.aovs.part || shot.settings.aovs.shadow);
    EXPECT_EQ(shot.settings.overscan_percent, 0.0);
    ASSERT_EQ(shot.surfaces.size(), 1u);
    ASSERT_EQ(shot.surfaces[0].patches.size(), 1u);
    EXPECT_EQ(shot.surfaces[0].patches[0].cp(3, 2), Vec3d(3, 2, 0));  // index i + 5 * j
    EXPECT_EQ(shot.surfaces[0].transform, Mat4d());
    ASSERT_EQ(shot.camera.keys().size(), 1u);
    EXPECT_EQ(shot.camera.aim(), CameraPath::Aim::LookAt);
    EXPECT_EQ(shot.camera.keys()[0].focal_mm, 35);
    EXPECT_EQ(shot.camera.at(1).filmback_w_mm, 36);
    EXPECT_EQ(shot.camera.at(1).filmback_h_mm, 24);
}

// The hash in every frame's header is of the bytes load_shot parsed: a shot file changed after it
// was loaded does not change it (the file is read once).
TEST(ShotFile, HashIsOfTheBytesRead) {
    const std::string text = minimal_shot().dump(1);
    const std::string path = write_shot_text("hashed", text);
    const Shot shot = load_shot(path);
    EXPECT_EQ(shot.hash, bytes_hash(text));
    EXPECT_EQ(shot.hash.size(), 16u);
    write_shot_text("hashed", text + "\n");  // the same shot, other bytes
    EXPECT_EQ(shot.hash, bytes_hash(text));
    EXPECT_NE(load_shot(path).hash, shot.hash);
}

TEST(ShotFile, FullShotLoadsEveryValue) {
    json shot = minimal_shot();
    shot["format"]["pixel_aspect"] = 2.0;
    shot["fps"] = "30000/1001";
    shot["output"] = "renders/demo.%04d.exr";
    shot["render"] = {{"samples", 64},
                      {"dicing_rate_px", 0.5},
                      {"offscreen_dicing_scale", 8},
                      {"compression", "DWAA"},
                      {"filter_width_px", 3}};
    shot["surfaces"][0]["name"] = "face";
    shot["surfaces"][0]["albedo"] = {0.1, 0.2, 0.3};
    shot["surfaces"][0]["transform"] = {{"translate", {1, 2, 3}}, {"scale", 2}};
    shot["camera"]["filmback_mm"] = {24.89, 18.66};
    shot["camera"]["keys"].push_back(
        {{"frame", 10}, {"position", {1, 0, 5}}, {"look_at", {0, 1, 0}}, {"roll_deg", 10}, {"focal_mm", 50}});
    shot["light"] = {{"direction", {0, 2, 0}}, {"color", {1, 0.5, 0.25}}, {"intensity", 2}};
    shot["sky"] = {{"color", {0.1, 0.1, 0.2}}, {"intensity", 0.5}, {"visible", true}};

    const Shot s = load_shot(write_shot("full", shot));
    EXPECT_EQ(s.format.pixel_aspect, 2.0);
    EXPECT_EQ(s.rate.numerator, 30000);
    EXPECT_EQ(s.rate.denominator, 1001);
    EXPECT_EQ(s.output, (test_folder() / "renders/demo.%04d.exr").string());
    EXPECT_EQ(s.settings.samples, 64);
    EXPECT_EQ(s.settings.dicing_rate_px, 0.5);
    EXPECT_EQ(s.settings.offscreen_dicing_scale, 8);
    EXPECT_EQ(s.settings.compression, ExrCompression::Dwaa);
    EXPECT_EQ(s.settings.filter_width_px, 3);
    EXPECT_EQ(s.surfaces[0].name, "face");
    EXPECT_EQ(s.surfaces[0].material.albedo, Vec3d(0.1, 0.2, 0.3));
    EXPECT_EQ(transform_point(s.surfaces[0].transform, Vec3d(1, 1, 1)), Vec3d(3, 4, 5));  // scale first
    EXPECT_EQ(s.camera.at(1).filmback_w_mm, 24.89);
    ASSERT_EQ(s.camera.keys().size(), 2u);
    EXPECT_EQ(s.camera.keys()[1].roll_deg, 10);
    EXPECT_EQ(s.camera.keys()[1].focal_mm, 50);
    EXPECT_EQ(s.camera.keys()[1].look_at, Vec3d(0, 1, 0));
    EXPECT_EQ(s.lights.distant.at(0).direction, Vec3d(0, 1, 0));  // normalised
    EXPECT_EQ(s.lights.distant.at(0).color, Vec3d(1, 0.5, 0.25));
    EXPECT_EQ(s.lights.distant.at(0).intensity, 2);
    EXPECT_EQ(s.lights.sky.color, Vec3d(0.1, 0.1, 0.2));
    EXPECT_EQ(s.lights.sky.intensity, 0.5);
    EXPECT_TRUE(s.lights.sky.visible);
}

// "aovs" replaces the default: listing some AOVs without Z drops Z; an empty list is the beauty only.
TEST(ShotFile, AovsAndOverscan) {
    json shot = minimal_shot();
    shot["render"] = {{"aovs", {"N", "partId", "albedo"}}, {"overscan_percent", 12.5}};
    const Shot s = load_shot(write_shot("aovs", shot));
    EXPECT_FALSE(s.settings.aovs.z);
    EXPECT_TRUE(s.settings.aovs.normal);
    EXPECT_TRUE(s.settings.aovs.part);
    EXPECT_TRUE(s.settings.aovs.albedo);
    EXPECT_FALSE(s.settings.aovs.position || s.settings.aovs.motion || s.settings.aovs.shadow);
    EXPECT_EQ(s.settings.overscan_percent, 12.5);

    shot["render"] = {{"aovs", {"N", "P", "motion", "albedo", "partId", "shadow", "Z"}}, {"overscan_percent", 50}};
    const Shot all = load_shot(write_shot("aovs_all", shot));
    const AovSelection& a = all.settings.aovs;
    EXPECT_TRUE(a.z && a.normal && a.position && a.motion && a.albedo && a.part && a.shadow);
    EXPECT_EQ(all.settings.overscan_percent, 50);

    shot["render"] = {{"aovs", json::array()}};
    const AovSelection none = load_shot(write_shot("aovs_none", shot)).settings.aovs;
    EXPECT_FALSE(none.z || none.normal || none.position || none.motion || none.albedo || none.part || none.shadow);
}

TEST(ShotFile, FpsAsArray) {
    json shot = minimal_shot();
    shot["fps"] = {24000, 1001};
    const Shot s = load_shot(write_shot("fps_array", shot));
    EXPECT_EQ(s.rate.numerator, 24000);
    EXPECT_EQ(s.rate.denominator, 1001);
}

TEST(ShotFile, AbsoluteOutputIsKept) {
    json shot = minimal_shot();
    shot["output"] = "/renders/x.####.exr";
    EXPECT_EQ(load_shot(write_shot("absolute_output", shot)).output, "/renders/x.####.exr");
}

TEST(ShotFile, BicubicSurfaceIsDegreeElevated) {
    json shot = minimal_shot();
    shot["surfaces"][0]["degree"] = 3;
    shot["surfaces"][0]["patches"] = {flat_patch(3)};
    const Shot s = load_shot(write_shot("bicubic", shot));
    ASSERT_EQ(s.surfaces[0].patches.size(), 1u);
    const BiquarticPatch& p = s.surfaces[0].patches[0];
    // The bicubic net (i, j, 0) over [0,3]^2 is the plane point (3u, 3w, 0); the elevated net keeps
    // the surface: its corners stay, its inner points are evenly spaced at 3/4 steps.
    EXPECT_EQ(p.cp(0, 0), Vec3d(0, 0, 0));
    EXPECT_EQ(p.cp(4, 4), Vec3d(3, 3, 0));
    EXPECT_NEAR(p.cp(1, 2).x, 0.75, 1e-12);
    EXPECT_NEAR(p.cp(1, 2).y, 1.5, 1e-12);
    const Vec3d mid = p.evaluate(0.5, 0.25);
    EXPECT_NEAR(mid.x, 1.5, 1e-12);
    EXPECT_NEAR(mid.y, 0.75, 1e-12);
}

TEST(ShotFile, TransformOrderIsScaleRotateTranslate) {
    json shot = minimal_shot();
    shot["surfaces"][0]["transform"] = {
        {"translate", {10, 0, 0}}, {"rotate_deg", {0, 0, 90}}, {"scale", {2, 1, 1}}};
    const Mat4d m = load_shot(write_shot("transform_order", shot)).surfaces[0].transform;
    const Vec3d p = transform_point(m, Vec3d(1, 0, 0));  // scaled to (2,0,0), rotated to (0,2,0), moved
    EXPECT_NEAR(p.x, 10, 1e-12);
    EXPECT_NEAR(p.y, 2, 1e-12);
    EXPECT_NEAR(p.z, 0, 1e-12);
}

TEST(ShotFile, TransformMatrixIsRowMajorRowVectors) {
    json shot = minimal_shot();
    shot["surfaces"][0]["transform"] = {{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1}}};
    const Mat4d m = load_shot(write_shot("transform_matrix", shot)).surfaces[0].transform;
    EXPECT_EQ(transform_point(m, Vec3d(1, 1, 1)), Vec3d(6, 7, 8));
}

TEST(ShotFile, RotationKeysLoad) {
    json shot = minimal_shot();
    shot["camera"]["keys"] = {{{"frame", 1}, {"position", {0, 0, 5}}, {"rotation_deg", {0, 90, 0}}},
                              {{"frame", 5}, {"position", {0, 0, 5}}, {"rotation_deg", {0, 0, 0}}}};
    const Shot s = load_shot(write_shot("rotation_keys", shot));
    EXPECT_EQ(s.camera.aim(), CameraPath::Aim::Rotation);
    EXPECT_EQ(s.camera.keys()[0].rotation_deg, Vec3d(0, 90, 0));
}

// --- one test per kind of mistake ----------------------------------------------------------

TEST(ShotFileErrors, MissingFile) {
    const std::string path = (test_folder() / "no_such_shot.json").string();
    EXPECT_EQ(load_error(path, ""), "cannot read the shot file: No such file or directory");
}

TEST(ShotFileErrors, AFaceFileIsNamedAsOne) {
    const std::string path = write_shot_text("a_face", R"({"kao_face": 1, "photos": {}})");
    const std::string e = load_error(path, "");
    EXPECT_NE(e.find("this is a face file"), std::string::npos) << e;
    EXPECT_NE(e.find("expected a shot file"), std::string::npos) << e;
}

TEST(ShotFileErrors, SyntaxErrorGivesLineAndColumn) {
    const std::string path =
        write_shot_text("syntax", "{\n  \"kao_shot\": 1,\n  \"format\": {\"width\": 320,}\n}\n");
    EXPECT_EQ(load_error(path, "/format"),
              "parse error at line 3, column 27: syntax error while parsing object key - unexpected '}'; "
              "expected string literal");
}

// Issue 16: a huge pixel aspect was accepted and a 64x36 render grew to 24 GB.
TEST(ShotFileErrors, APixelAspectOutsideAnamorphicRangeIsRefused) {
    for (const double aspect : {9223372036854775808.0, 4.5, 0.2}) {
        json shot = minimal_shot();
        shot["format"]["pixel_aspect"] = aspect;
        const std::string m = load_error("pixel_aspect", shot, "/format/pixel_aspect");
        EXPECT_NE(m.find("expected a pixel aspect ratio from 0.25 to 4"), std::string::npos) << m;
    }
}

// Issue 16: each value that could make a render exhaust memory or time has a limit (io/shot_limits.h).
TEST(ShotFileErrors, RenderValuesThatWouldExhaustTheMachineAreRefused) {
    struct Case {
        const char* section;
        const char* key;
        json value;
        const char* pointer;
        const char* expectation;
    };
    const Case cases[] = {
        {"render", "dicing_rate_px", 0.001, "/render/dicing_rate_px", "a triangle edge length of at least 0.25 pixels"},
        {"render", "offscreen_dicing_scale", 1e-9, "/render/offscreen_dicing_scale", "a scale from 1 to 1000"},
        {"render", "filter_width_px", 1e6, "/render/filter_width_px", "a filter width from 0.01 to 16 pixels"},
        {"render", "samples", 65537, "/render/samples", "an integer from 1 to 65536"},
    };
    for (const Case& c : cases) {
        json shot = minimal_shot();
        shot[c.section][c.key] = c.value;
        const std::string m = load_error(c.key, shot, c.pointer);
        EXPECT_NE(m.find(c.expectation), std::string::npos) << m;
    }
}

TEST(ShotFileErrors, AFrameOfTooManyPixelsIsRefusedWithItsSizeAndTheLimit) {
    json shot = minimal_shot();
    shot["format"]["width"] = 16384;
    shot["format"]["height"] = 9216;
    std::string m = load_error("huge_frame", shot, "/format");
    EXPECT_NE(m.find("at most 35389440 pixels (8192 x 4320), got 16384 x 9216 = 150994944 pixels"), std::string::npos) << m;
    // 8K DCI itself is allowed; 50% overscan on it is not.
    shot["format"]["width"] = 8192;
    shot["format"]["height"] = 4320;
    EXPECT_NO_THROW(load_shot(write_shot("frame_8k", shot)));
    shot["render"]["overscan_percent"] = 50;
    m = load_error("frame_8k_overscan", shot, "/format");
    EXPECT_NE(m.find("with 50% overscan per side = 141557760 pixels"), std::string::npos) << m;
}

TEST(ShotFileErrors, AFrameRangeOfMoreThanAMillionFramesIsRefused) {
    json shot = minimal_shot();
    shot["frames"] = {-100000000, 100000000};
    const std::string m = load_error("long_range", shot, "/frames");
    EXPECT_NE(m.find("a range of at most 1000000 frames, got 200000001"), std::string::npos) << m;
}

TEST(ShotFileErrors, DuplicateKey) {
    const std::string path = write_shot_text("duplicate", R"({"kao_shot": 1, "fps": 25, "fps": 30})");
    EXPECT_EQ(load_error(path, "/fps"), "duplicate key \"fps\"");
}

TEST(ShotFileErrors, TopLevelNotAnObject) {
    EXPECT_EQ(load_error(write_shot_text("top_level", "[1, 2]"), ""),
              "expected a JSON object at the top level, got [1,2]");
}

TEST(ShotFileErrors, MissingRequiredKey) {
    json shot = minimal_shot();
    shot["format"].erase("height");
    EXPECT_EQ(load_error("missing_height", shot, "/format"),
              "missing required key \"height\" (expected a positive integer up to 16384)");
    shot = minimal_shot();
    shot.erase("camera");
    EXPECT_EQ(load_error("missing_camera", shot, ""),
              "missing required key \"camera\" (expected a camera object {filmback_mm, keys})");
}

TEST(ShotFileErrors, UnknownKeyWithDidYouMean) {
    json shot = minimal_shot();
    shot["camera"]["keys"][0]["fcal_mm"] = 35;
    EXPECT_EQ(load_error("did_you_mean", shot, "/camera/keys/0/fcal_mm"),
              "unknown key \"fcal_mm\" (did you mean \"focal_mm\"?)");
}

TEST(ShotFileErrors, UnknownKeyWithoutCloseMatchListsTheKeys) {
    json shot = minimal_shot();
    shot["sky"] = {{"brightness", 1}};
    EXPECT_EQ(load_error("unknown_key", shot, "/sky/brightness"),
              "unknown key \"brightness\" (expected one of color, intensity, visible, samples)");
}

TEST(ShotFileErrors, WrongType) {
    json shot = minimal_shot();
    shot["camera"]["keys"][0]["focal_mm"] = "35mm";
    EXPECT_EQ(load_error("focal_string", shot, "/camera/keys/0/focal_mm"),
              "expected a positive number, got \"35mm\"");
    shot = minimal_shot();
    shot["sky"] = {{"visible", 1}};
    EXPECT_EQ(load_error("visible_number", shot, "/sky/visible"), "expected true or false, got 1");
}

TEST(ShotFileErrors, NonPositiveWidth) {
    json shot = minimal_shot();
    shot["format"]["width"] = 0;
    EXPECT_EQ(load_error("width_zero", shot, "/format/width"),
              "expected a positive integer up to 16384, got 0");
    shot["format"]["width"] = 16385;
    EXPECT_EQ(load_error("width_huge", shot, "/format/width"),
              "expected a positive integer up to 16384, got 16385");
    shot["format"]["width"] = 320.5;
    EXPECT_EQ(load_error("width_fraction", shot, "/format/width"),
              "expected a positive integer up to 16384, got 320.5");
}

TEST(ShotFileErrors, BadFpsString) {
    const std::string expected =
        "expected a frame rate: a positive integer like 25, a string like \"30000/1001\" or an array like "
        "[30000, 1001], got ";
    json shot = minimal_shot();
    for (const char* bad : {"29.97", "30000/0", "30000/", "/1001", "abc", "-25", "30000/1001/1"}) {
        shot["fps"] = bad;
        EXPECT_EQ(load_error("fps_string", shot, "/fps"), expected + "\"" + bad + "\"");
    }
    shot["fps"] = 0;
    EXPECT_EQ(load_error("fps_zero", shot, "/fps"), expected + "0");
    shot["fps"] = {30000, 0};
    EXPECT_EQ(load_error("fps_array_zero", shot, "/fps/1"), "expected a positive integer, got 0");
}

TEST(ShotFileErrors, ReversedFrames) {
    json shot = minimal_shot();
    shot["frames"] = {10, 1};
    EXPECT_EQ(load_error("reversed_frames", shot, "/frames"),
              "expected [start, end] with integers start <= end, got [10,1]");
    shot["frames"] = {1};
    EXPECT_EQ(load_error("one_frame_number", shot, "/frames"),
              "expected [start, end] with integers start <= end, got [1]");
}

TEST(ShotFileErrors, PatchWith24Points) {
    json shot = minimal_shot();
    shot["surfaces"][0]["patches"].push_back(flat_patch(4));
    shot["surfaces"][0]["patches"][1].erase(24);
    EXPECT_EQ(load_error("patch_24", shot, "/surfaces/0/patches/1"),
              "expected 25 control points [x, y, z] (a degree 4 patch), got 24 points");
}

TEST(ShotFileErrors, BicubicPatchWithBiquarticCount) {
    json shot = minimal_shot();
    shot["surfaces"][0]["degree"] = 3;
    EXPECT_EQ(load_error("bicubic_25", shot, "/surfaces/0/patches/0"),
              "expected 16 control points [x, y, z] (a degree 3 patch), got 25 points");
}

TEST(ShotFileErrors, BadDegree) {
    json shot = minimal_shot();
    shot["surfaces"][0]["degree"] = 5;
    EXPECT_EQ(load_error("degree_5", shot, "/surfaces/0/degree"),
              "expected 3 (bicubic, 16 points a patch) or 4 (biquartic, 25 points), got 5");
}

TEST(ShotFileErrors, PointWithTwoNumbers) {
    json shot = minimal_shot();
    shot["surfaces"][0]["patches"][0][7] = {1, 2};
    EXPECT_EQ(load_error("point_2", shot, "/surfaces/0/patches/0/7"),
              "expected a point [x, y, z] of 3 numbers, got [1,2]");
}

TEST(ShotFileErrors, PointWithAString) {
    json shot = minimal_shot();
    shot["surfaces"][0]["patches"][0][7] = {1, "2", 3};
    EXPECT_EQ(load_error("point_string", shot, "/surfaces/0/patches/0/7/1"), "expected a number, got \"2\"");
}

TEST(ShotFileErrors, NonFiniteNumber) {
    std::string text = minimal_shot().dump();
    const std::string point = "[3,1,0]";  // point 8 of the patch
    const size_t at = text.find(point);
    text.replace(at, point.size(), "[3,1e999,0]");
    EXPECT_EQ(load_error(write_shot_text("non_finite", text), "/surfaces/0/patches/0/8/1"),
              "expected a finite number, got 1e999 (line 1, column " + std::to_string(at + 4) + ")");
}

TEST(ShotFileErrors, EmptySurfaces) {
    json shot = minimal_shot();
    shot["surfaces"] = json::array();
    EXPECT_EQ(load_error("no_surfaces", shot, "/surfaces"),
              "expected an array of at least one surface, got []");
}

TEST(ShotFileErrors, BadCompression) {
    json shot = minimal_shot();
    shot["render"] = {{"compression", "zip9"}};
    EXPECT_EQ(load_error("compression", shot, "/render/compression"),
              "expected an EXR compression (none, rle, zips, zip, piz, pxr24, b44, b44a, dwaa, dwab), got "
              "\"zip9\"");
}

TEST(ShotFileErrors, CompressionNotAString) {
    json shot = minimal_shot();
    shot["render"] = {{"compression", 5}};
    EXPECT_EQ(load_error("compression_number", shot, "/render/compression"),
              "expected an EXR compression name like \"zip\", got 5");
}

TEST(ShotFileErrors, UnknownAovListsTheChoices) {
    json shot = minimal_shot();
    shot["render"] = {{"aovs", {"Z", "normal"}}};
    EXPECT_EQ(load_error("aov_unknown", shot, "/render/aovs/1"),
              "unknown AOV \"normal\": expected one of \"Z\", \"N\", \"P\", \"motion\", \"albedo\", "
              "\"partId\", \"shadow\"");
    shot["render"] = {{"aovs", {"partID"}}};
    EXPECT_EQ(load_error("aov_near", shot, "/render/aovs/0").substr(0, 45),
              "unknown AOV \"partID\" (did you mean \"partId\"?)");
}

TEST(ShotFileErrors, BadAovLists) {
    json shot = minimal_shot();
    shot["render"] = {{"aovs", {"N", "P", "N"}}};
    EXPECT_EQ(load_error("aov_twice", shot, "/render/aovs/2"), "AOV \"N\" is listed twice");
    shot["render"] = {{"aovs", "N"}};
    EXPECT_EQ(load_error("aov_string", shot, "/render/aovs").substr(0, 30), "expected an array of AOV names");
    shot["render"] = {{"aovs", {"N", 3}}};
    EXPECT_EQ(load_error("aov_number", shot, "/render/aovs/1").substr(0, 23), "expected an AOV name, o");
}

TEST(ShotFileErrors, OverscanOutOfRange) {
    json shot = minimal_shot();
    for (const json& bad : {json(60), json(-1), json("10%")}) {
        shot["render"] = {{"overscan_percent", bad}};
        EXPECT_EQ(load_error("overscan", shot, "/render/overscan_percent"),
                  "expected a percentage from 0 to 50 (per side), got " + bad.dump());
    }
}

TEST(ShotFileErrors, SamplesOutOfRange) {
    json shot = minimal_shot();
    shot["render"] = {{"samples", 0}};
    EXPECT_EQ(load_error("samples", shot, "/render/samples"), "expected an integer from 1 to 65536, got 0");
}

TEST(ShotFileErrors, MalformedOutputToken) {
    json shot = minimal_shot();
    shot["output"] = "out.%0xd.exr";
    EXPECT_EQ(load_error("output_token", shot, "/output"),
              "malformed frame token \"%0x\" in \"out.%0xd.exr\"; expected #### or a printf-style %d, %4d or "
              "%04d");
}

TEST(ShotFileErrors, MixedLookAtAndRotationKeys) {
    json shot = minimal_shot();
    shot["camera"]["keys"].push_back({{"frame", 5}, {"position", {0, 0, 5}}, {"rotation_deg", {0, 0, 0}}});
    EXPECT_EQ(load_error("mixed_aim", shot, "/camera/keys/1/rotation_deg"),
              "expected \"look_at\" like /camera/keys/0 (all keys of a camera path aim the same way), got "
              "\"rotation_deg\"");
}

TEST(ShotFileErrors, KeyWithBothOrNeitherAim) {
    json shot = minimal_shot();
    shot["camera"]["keys"][0]["rotation_deg"] = {0, 0, 0};
    EXPECT_EQ(load_error("both_aims", shot, "/camera/keys/0/rotation_deg"),
              "expected either \"look_at\" or \"rotation_deg\", not both");
    shot["camera"]["keys"][0].erase("rotation_deg");
    shot["camera"]["keys"][0].erase("look_at");
    EXPECT_EQ(load_error("no_aim", shot, "/camera/keys/0"),
              "missing required key \"look_at\" or \"rotation_deg\" (expected the camera's aim)");
}

TEST(ShotFileErrors, NonIncreasingKeyFrames) {
    json shot = minimal_shot();
    shot["camera"]["keys"].push_back({{"frame", 5}, {"position", {0, 0, 5}}, {"look_at", {0, 0, 0}}});
    shot["camera"]["keys"].push_back({{"frame", 5}, {"position", {0, 0, 6}}, {"look_at", {0, 0, 0}}});
    EXPECT_EQ(load_error("key_frames", shot, "/camera/keys/2/frame"),
              "expected a frame after 5 (key frames strictly increase), got 5");
}

TEST(ShotFileErrors, NonPositiveFocalLength) {
    json shot = minimal_shot();
    shot["camera"]["keys"][0]["focal_mm"] = -35;
    EXPECT_EQ(load_error("focal_negative", shot, "/camera/keys/0/focal_mm"),
              "expected a positive number, got -35");
}

TEST(ShotFileErrors, WrongVersion) {
    json shot = minimal_shot();
    shot["kao_shot"] = 2;
    shot["new_feature"] = true;  // the version is reported, not the key a newer kao knows
    EXPECT_EQ(load_error("version", shot, "/kao_shot"),
              "expected 1 (the shot file version this kao reads), got 2");
    shot.erase("kao_shot");
    EXPECT_EQ(load_error("no_version", shot, ""),
              "missing required key \"kao_shot\" (expected 1 (the shot file version this kao reads))");
}

TEST(ShotFileErrors, AlbedoOutOfRange) {
    json shot = minimal_shot();
    shot["surfaces"][0]["albedo"] = {0.5, 1.5, 0.5};
    EXPECT_EQ(load_error("albedo", shot, "/surfaces/0/albedo/1"), "expected a number from 0 to 1, got 1.5");
}

TEST(ShotFileErrors, ZeroLightDirection) {
    json shot = minimal_shot();
    shot["light"] = {{"direction", {0, 0, 0}}};
    EXPECT_EQ(load_error("light_direction", shot, "/light/direction"),
              "expected a non-zero direction [x, y, z] toward the light, got [0,0,0]");
}

TEST(ShotFileErrors, MatrixWithOtherTransformKeys) {
    json shot = minimal_shot();
    shot["surfaces"][0]["transform"] = {{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}},
                                        {"scale", 2}};
    EXPECT_EQ(load_error("matrix_and_scale", shot, "/surfaces/0/transform/scale"),
              "expected either \"matrix\" or translate/rotate_deg/scale, not both");
}

TEST(ShotFileErrors, ColumnMajorMatrix) {
    json shot = minimal_shot();
    shot["surfaces"][0]["transform"] = {{"matrix", {1, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1}}};
    EXPECT_EQ(load_error("column_major", shot, "/surfaces/0/transform/matrix"),
              "expected an affine matrix: elements 3, 7, 11, 15 must be 0, 0, 0, 1 (row-major, row vectors: "
              "translation goes in elements 12, 13, 14; is it column-major?)");
}

TEST(ShotFileErrors, ZeroScale) {
    json shot = minimal_shot();
    shot["surfaces"][0]["transform"] = {{"scale", {1, 0, 1}}};
    EXPECT_EQ(load_error("zero_scale", shot, "/surfaces/0/transform/scale/1"),
              "expected a non-zero number, got 0");
}

TEST(ShotFileErrors, PointerEscapesSlashAndTilde) {
    json shot = minimal_shot();
    shot["format"]["a/b~c"] = 1;
    EXPECT_EQ(load_error("escaped_key", shot, "/format/a~1b~0c").substr(0, 19), "unknown key \"a/b~c\"");
}

// --- motion blur ------------------------------------------------------------------------------

TEST(ShotFile, MotionBlurIsReadWithItsDefaults) {
    json shot = minimal_shot();
    EXPECT_EQ(load_shot(write_shot("no_blur", shot)).settings.motion_blur.shutter, 0.0);
    shot["render"] = {{"motion_blur", {{"shutter", 0.5}, {"position", "open"}, {"steps", 5}}}};
    const MotionBlur m = load_shot(write_shot("blur", shot)).settings.motion_blur;
    EXPECT_EQ(m.shutter, 0.5);
    EXPECT_FALSE(m.centered);
    EXPECT_EQ(m.steps, 5);
    shot["render"] = {{"motion_blur", {{"shutter", 0.25}}}};
    const MotionBlur d = load_shot(write_shot("blur_defaults", shot)).settings.motion_blur;
    EXPECT_EQ(d.shutter, 0.25);
    EXPECT_TRUE(d.centered);
    EXPECT_EQ(d.steps, 2);
}

TEST(ShotFileErrors, BadMotionBlur) {
    json shot = minimal_shot();
    shot["render"] = {{"motion_blur", {{"shutter", 1.5}}}};
    EXPECT_EQ(load_error("blur_shutter", shot, "/render/motion_blur/shutter"),
              "expected a shutter from 0 (closed: no blur) to 1 frame (0.5 = 180 degrees), got 1.5");
    shot["render"] = {{"motion_blur", {{"position", "middle"}}}};
    EXPECT_EQ(load_error("blur_position", shot, "/render/motion_blur/position"),
              "expected \"centered\" (on the frame) or \"open\" (opening on the frame), got \"middle\"");
    shot["render"] = {{"motion_blur", {{"steps", 1}}}};
    EXPECT_EQ(load_error("blur_steps", shot, "/render/motion_blur/steps"),
              "expected a number of time steps from 2 to 16, got 1");
    shot["render"] = {{"motion_blur", 0.5}};
    EXPECT_EQ(load_error("blur_number", shot, "/render/motion_blur"),
              "expected an object {shutter, position, steps}, got 0.5");
    shot["render"] = {{"motion_blur", {{"angle", 180}}}};
    EXPECT_EQ(load_error("blur_key", shot, "/render/motion_blur/angle").substr(0, 19), "unknown key \"angle\"");
}

}  // namespace
}  // namespace kao
