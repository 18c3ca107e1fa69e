// Camera path: keys are hit exactly, motion is C1 between them, film-camera conventions.
#include "scene/camera_path.h"
#include "scene/frame_rate.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

Vec3d position(const CameraState& s) { return Vec3d(s.camera_to_world[3][0], s.camera_to_world[3][1], s.camera_to_world[3][2]); }

CameraPath three_keys() {
    std::vector<CameraKey> k(3);
    k[0].frame = 1; k[0].position = Vec3d(0, 0, 5); k[0].focal_mm = 35;
    k[1].frame = 13; k[1].position = Vec3d(3, 1, 4); k[1].focal_mm = 50;
    k[2].frame = 40; k[2].position = Vec3d(5, 2, -1); k[2].focal_mm = 40;
    return CameraPath(k, CameraPath::Aim::LookAt, 36, 24);
}

TEST(CameraPath, PassesThroughItsKeys) {
    const CameraPath path = three_keys();
    for (const CameraKey& k : path.keys()) {
        const CameraState s = path.at(k.frame);
        EXPECT_LT((position(s) - k.position).length(), 1e-12);
        EXPECT_DOUBLE_EQ(s.focal_mm, k.focal_mm);
    }
}

TEST(CameraPath, IsC1AcrossKeys) {
    const CameraPath path = three_keys();
    const double h = 1e-4;
    const double f = 13;  // a key between two spans of different lengths
    const Vec3d left = (position(path.at(f)) - position(path.at(f - h))) / h;
    const Vec3d right = (position(path.at(f + h)) - position(path.at(f))) / h;
    EXPECT_LT((left - right).length(), 1e-3);
    const double fl = (path.at(f).focal_mm - path.at(f - h).focal_mm) / h;
    const double fr = (path.at(f + h).focal_mm - path.at(f).focal_mm) / h;
    EXPECT_NEAR(fl, fr, 1e-3);
    // And it actually moves smoothly between keys (not a step).
    EXPECT_GT((position(path.at(7)) - position(path.at(1))).length(), 0.5);
}

TEST(CameraPath, LooksAtItsTarget) {
    std::vector<CameraKey> k(1);
    k[0].position = Vec3d(2, 3, 4);
    k[0].look_at = Vec3d(-1, 0, 1);
    const CameraState s = CameraPath(k, CameraPath::Aim::LookAt, 36, 24).at(0);
    Vec3d target;
    s.world_to_camera().multVecMatrix(k[0].look_at, target);
    EXPECT_NEAR(target.x, 0, 1e-12);
    EXPECT_NEAR(target.y, 0, 1e-12);
    EXPECT_LT(target.z, 0);  // in front: the camera looks down -Z
}

TEST(CameraPath, RotationAimUsesEulerDegrees) {
    std::vector<CameraKey> k(1);
    k[0].position = Vec3d(0, 0, 0);
    k[0].rotation_deg = Vec3d(0, 90, 0);
    const CameraState s = CameraPath(k, CameraPath::Aim::Rotation, 36, 24).at(0);
    Vec3d forward;
    s.camera_to_world.multDirMatrix(Vec3d(0, 0, -1), forward);
    EXPECT_LT((forward - Vec3d(-1, 0, 0)).length(), 1e-12);  // yaw +90 turns -Z toward -X
}

TEST(FrameRate, NtscTimesAreExact) {
    const FrameRate ntsc{30000, 1001};
    EXPECT_DOUBLE_EQ(ntsc.seconds(30000), 1001.0);
    EXPECT_DOUBLE_EQ((FrameRate{25, 1}.seconds(50)), 2.0);
    EXPECT_NEAR((FrameRate{60000, 1001}.fps()), 59.94005994, 1e-8);
}

}  // namespace
}  // namespace kao
