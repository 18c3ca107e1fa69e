// Nuke .chan cameras in shots: a known move (its pan crossing +-180° as trackers write it) comes
// back at every frame to 1e-9 with ZXY rotations, its vfov as the rendered vertical field of
// view, no spin between the frames around the wrap; mistakes name the file and the line.
#include "io/shot_file.h"
#include "support/camera_checks.h"
#include "support/shot_json.h"
#include <gtest/gtest.h>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace kao {
namespace {

using nlohmann::json;

double radians(double deg) { return deg * kPi / 180.0; }

struct Pose {
    Vec3d t, r;
    double vfov;
};

// The move: a dolly, a tilt and roll that wobble, a pan from 153° to 240°.
Pose pose_at(int f) {
    return {Vec3d(0.1 * f, 1 + 0.05 * f, 5 - 0.2 * f), Vec3d(10 * std::sin(f / 5.0), 150 + 3.0 * f, 2 * std::cos(f)),
            30 + 0.2 * f};
}

// The pose's lines as Nuke writes them: angles in (-180, 180].
std::string chan_text(int first, int last, bool vfov = true) {
    std::ostringstream s;
    s << std::setprecision(17);
    for (int f = first; f <= last; ++f) {
        const Pose p = pose_at(f);
        const double pan = p.r.y > 180 ? p.r.y - 360 : p.r.y;
        s << f << ' ' << p.t.x << ' ' << p.t.y << ' ' << p.t.z << ' ' << p.r.x << ' ' << pan << ' ' << p.r.z;
        if (vfov) s << ' ' << p.vfov;
        s << '\n';
    }
    return s.str();
}

std::string chan_path(const std::string& name) { return (test::shot_test_folder() / (name + ".chan")).string(); }

// A 320x180 shot of `frames` whose camera is `camera` with `text` written beside it as name.chan.
std::string shot_with(const std::string& name, const std::string& text, json camera, json frames = {1, 30}) {
    std::ofstream(chan_path(name)) << text;
    json shot = test::minimal_shot();
    shot["frames"] = frames;
    camera["chan"] = name + ".chan";
    shot["camera"] = camera;
    return test::write_shot(name, shot);
}

// Roll about Z, then tilt about X, then pan about Y (world axes): Nuke's ZXY.
Vec3d zxy(const Vec3d& r_deg, Vec3d v) {
    v = rotate_about(v, Vec3d(0, 0, 1), radians(r_deg.z));
    v = rotate_about(v, Vec3d(1, 0, 0), radians(r_deg.x));
    return rotate_about(v, Vec3d(0, 1, 0), radians(r_deg.y));
}

Vec3d forward_of(const CameraState& s) { return transform_direction(s.camera_to_world, Vec3d(0, 0, -1)); }

TEST(ChanCamera, AKnownMoveComesBackAtEveryFrame) {
    const Shot shot = load_shot(shot_with("move", chan_text(1, 30), json::object()));
    const double aspect = 320.0 / 180.0;
    for (int f = 1; f <= 30; ++f) {
        const Pose p = pose_at(f);
        const CameraState s = shot.camera.at(f);
        const Mat4d& m = s.camera_to_world;
        EXPECT_LT((Vec3d(m[3][0], m[3][1], m[3][2]) - p.t).length(), 1e-9) << "frame " << f;
        EXPECT_LT((forward_of(s) - zxy(p.r, Vec3d(0, 0, -1))).length(), 1e-9) << "frame " << f;
        EXPECT_LT((transform_direction(m, Vec3d(0, 1, 0)) - zxy(p.r, Vec3d(0, 1, 0))).length(), 1e-9) << "frame " << f;
        // No filmback given: a 36 mm back of the format's aspect, so vfov is the picture's.
        EXPECT_NEAR(s.focal_mm, (36 / aspect) / (2 * std::tan(radians(p.vfov / 2))), 1e-9) << "frame " << f;
        EXPECT_NEAR(test::rendered_vertical_fov_deg(s, shot.format), p.vfov, 1e-4) << "frame " << f;
    }
    // Frame 10 pans 180°, frame 11 183° (written -177°): in between the camera turns 1.5°, not 178.5°.
    const double step = std::acos(forward_of(shot.camera.at(10)).dot(forward_of(shot.camera.at(11))));
    const double half = std::acos(forward_of(shot.camera.at(10)).dot(forward_of(shot.camera.at(10.5))));
    EXPECT_LT(half, step);
    EXPECT_GT(half, 0.3 * step);
}

TEST(ChanCamera, AGivenFilmbackIsTheApertureTheVfovWasMeasuredOn) {
    const Shot shot = load_shot(shot_with("aperture", chan_text(1, 30), {{"filmback_mm", {24.576, 18.672}}}));
    const CameraState s = shot.camera.at(7);
    EXPECT_DOUBLE_EQ(s.filmback_w_mm, 24.576);
    EXPECT_NEAR(s.focal_mm, 18.672 / (2 * std::tan(radians(pose_at(7).vfov / 2))), 1e-9);
}

TEST(ChanCamera, FrameOffsetAndAFocalLengthForFilesWithoutVfov) {
    const Shot shot = load_shot(shot_with("offset", chan_text(1, 10, false), {{"frame_offset", 1000}, {"focal_mm", 50}},
                                          {1001, 1010}));
    const CameraState s = shot.camera.at(1005);
    EXPECT_LT((Vec3d(s.camera_to_world[3][0], s.camera_to_world[3][1], s.camera_to_world[3][2]) - pose_at(5).t).length(), 1e-9);
    EXPECT_DOUBLE_EQ(s.focal_mm, 50);

    std::string m = test::load_error("offset_no_focal", [] {
        json no_focal = test::minimal_shot();
        std::ofstream(chan_path("no_focal")) << chan_text(1, 10, false);
        no_focal["camera"] = {{"chan", "no_focal.chan"}};
        return no_focal;
    }(), "/camera");
    EXPECT_NE(m.find("missing required key \"focal_mm\""), std::string::npos) << m;
}

TEST(ChanCamera, BadLinesNameTheFileAndTheLine) {
    std::string text = chan_text(1, 30);
    const size_t third = text.find('\n', text.find('\n') + 1) + 1;
    text.replace(third, text.find('\n', third) - third, "3 0.3 1.15 4.4 1.1 159");
    std::string m = test::load_error_in(shot_with("columns", text, json::object()), chan_path("columns"), "line 3");
    EXPECT_NE(m.find("6 columns: expected 8 (frame tx ty tz rx ry rz vfov_deg) or 7 (without vfov_deg)"),
              std::string::npos) << m;

    const std::string mixed = "# frame tx ty tz rx ry rz vfov\n\n" + chan_text(1, 2) + chan_text(3, 30, false);
    m = test::load_error_in(shot_with("mixed", mixed, json::object()), chan_path("mixed"), "line 5");
    EXPECT_NE(m.find("7 columns: expected 8 (frame tx ty tz rx ry rz vfov_deg) like line 3"), std::string::npos) << m;

    m = test::load_error_in(shot_with("word", "1 0 0 five 0 0 0 30\n", json::object()), chan_path("word"), "line 1");
    EXPECT_NE(m.find("column 4 is \"five\": expected a finite number"), std::string::npos) << m;

    m = test::load_error_in(shot_with("order", chan_text(1, 3) + chan_text(3, 30), json::object()), chan_path("order"),
                            "line 4");
    EXPECT_NE(m.find("frame 3 after frame 3 on line 3"), std::string::npos) << m;

    const std::string short_shot = shot_with("short", chan_text(1, 20), json::object());
    m = test::load_error_in(short_shot, chan_path("short"), "");
    EXPECT_NE(m.find("its lines run from frame 1 to 20 (frame_offset 0), the shot's frames from 1 to 30"),
              std::string::npos) << m;
    // Issue 16: and the shot's place that names the file.
    EXPECT_NE(m.find("(the camera file of " + short_shot + ": /camera/chan)"), std::string::npos) << m;
    m = test::load_error_in(shot_with("word_named", "1 0 0 five 0 0 0 30\n", json::object()), chan_path("word_named"),
                            "line 1");
    EXPECT_NE(m.find(": /camera/chan)"), std::string::npos) << m;
}

}  // namespace
}  // namespace kao
