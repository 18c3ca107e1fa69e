// Cameras for match-moves in the scene layer: ZXY Euler keys (Nuke's order) and a camera carried
// by an animated node chain, sampled at (frame - start_frame) / fps seconds with scale removed.
#include "scene/camera_path.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

Vec3d position(const CameraState& s) { return Vec3d(s.camera_to_world[3][0], s.camera_to_world[3][1], s.camera_to_world[3][2]); }
Vec3d direction(const CameraState& s, const Vec3d& d) { return transform_direction(s.camera_to_world, d); }
double radians(double deg) { return deg * kPi / 180.0; }

TEST(NodeCamera, ZxyKeysTurnAboutZThenXThenY) {
    std::vector<CameraKey> k(1);
    k[0].position = Vec3d(1, 2, 3);
    k[0].rotation_deg = Vec3d(30, 40, 50);
    const CameraState s = CameraPath(k, CameraPath::Aim::Rotation, 36, 24, EulerOrder::ZXY).at(0);
    const auto turned = [](Vec3d v) {  // roll about Z, then tilt about X, then pan about Y (world axes)
        v = rotate_about(v, Vec3d(0, 0, 1), radians(50));
        v = rotate_about(v, Vec3d(1, 0, 0), radians(30));
        return rotate_about(v, Vec3d(0, 1, 0), radians(40));
    };
    EXPECT_LT((direction(s, Vec3d(0, 0, -1)) - turned(Vec3d(0, 0, -1))).length(), 1e-12);
    EXPECT_LT((direction(s, Vec3d(0, 1, 0)) - turned(Vec3d(0, 1, 0))).length(), 1e-12);
    EXPECT_LT((position(s) - Vec3d(1, 2, 3)).length(), 1e-12);
    // The same angles in XYZ order are another orientation: the order is really used.
    const CameraState xyz = CameraPath(k, CameraPath::Aim::Rotation, 36, 24).at(0);
    EXPECT_GT((direction(xyz, Vec3d(0, 0, -1)) - turned(Vec3d(0, 0, -1))).length(), 0.1);
}

// A parent that scales by 2 and moves along +X at 1 unit per second; its child, the camera,
// stands 5 units along +Z and pans +90° about Y over the first second.
NodeCamera rig() {
    AnimatedNode camera, parent;
    camera.translation = Vec3d(0, 0, 5);
    camera.rotation_keys.rotation = true;
    camera.rotation_keys.times = {0.0, 1.0};
    const double h = std::sqrt(0.5);
    camera.rotation_keys.values = {0, 0, 0, 1, 0, h, 0, h};
    parent.scale = Vec3d(2, 2, 2);
    parent.translation_keys.times = {0.0, 2.0};
    parent.translation_keys.values = {0, 0, 0, 2, 0, 0};
    NodeCamera c;
    c.chain = {camera, parent};
    c.start_frame = 101;
    c.rate = FrameRate{24, 1};
    c.focal_mm = 42;
    return c;
}

TEST(NodeCamera, SamplesTheChainAtShotTimeWithoutScale) {
    const CameraPath path(rig(), 36, 20.25);
    for (const double frame : {101.0, 107.0, 112.5, 125.0, 140.0}) {
        const double t = (frame - 101) / 24.0, pan = radians(90 * std::min(t, 1.0));
        const CameraState s = path.at(frame);
        EXPECT_LT((position(s) - Vec3d(std::min(t, 2.0), 0, 10)).length(), 1e-12) << "frame " << frame;
        EXPECT_LT((direction(s, Vec3d(0, 0, -1)) - Vec3d(-std::sin(pan), 0, -std::cos(pan))).length(), 1e-12);
        EXPECT_NEAR(direction(s, Vec3d(1, 0, 0)).length(), 1.0, 1e-12);  // the parent's scale is gone
        EXPECT_LT((direction(s, Vec3d(0, 1, 0)) - Vec3d(0, 1, 0)).length(), 1e-12);
        EXPECT_DOUBLE_EQ(s.focal_mm, 42);
        EXPECT_DOUBLE_EQ(s.filmback_h_mm, 20.25);
    }
}

TEST(NodeCamera, FocalForFovIsTheFilmbacksAngle) {
    EXPECT_NEAR(focal_for_fov(90, 36), 18, 1e-12);
    EXPECT_NEAR(2 * std::atan(24 / (2 * focal_for_fov(33.4, 24))) * 180 / kPi, 33.4, 1e-12);
}

}  // namespace
}  // namespace kao
