// The shot's camera: a film camera (focal length and filmback in mm, horizontal fit) moving along
// keyframes of position, aim (a look-at point or Euler rotation) and focal length, interpolated C1
// (Catmull-Rom tangents on a Hermite curve, non-uniform in frame spacing) at exact frame times.
#pragma once
#include "base/math.h"
#include <vector>

namespace kao {

struct CameraKey {
    double frame = 0;
    Vec3d position{0, 0, 5};
    Vec3d look_at{0, 0, 0};        // used when the path aims by look-at
    Vec3d rotation_deg{0, 0, 0};   // used when the path aims by rotation: XYZ Euler, degrees
    double roll_deg = 0;           // look-at only: roll about the view axis
    double focal_mm = 35;
};

// The camera at one time: camera-to-world placement (camera looks down -Z, +Y up) and its lens.
struct CameraState {
    Mat4d camera_to_world;
    double focal_mm = 35;
    double filmback_w_mm = 36;  // horizontal aperture: the fit axis
    double filmback_h_mm = 24;  // vertical aperture (informational: horizontal fit)
    double near = 1e-3;
    Mat4d world_to_camera() const { return camera_to_world.inverse(); }
};

class CameraPath {
public:
    enum class Aim { LookAt, Rotation };

    CameraPath() = default;
    CameraPath(std::vector<CameraKey> keys, Aim aim, double filmback_w_mm, double filmback_h_mm);

    CameraState at(double frame) const;
    const std::vector<CameraKey>& keys() const { return keys_; }
    Aim aim() const { return aim_; }

private:
    std::vector<CameraKey> keys_;  // sorted by frame, at least one
    Aim aim_ = Aim::LookAt;
    double filmback_w_ = 36, filmback_h_ = 24;
};

// The camera-to-world matrix of a camera at `eye` looking at `target`, world +Y up, rolled.
Mat4d look_at_matrix(const Vec3d& eye, const Vec3d& target, double roll_deg);

}  // namespace kao
