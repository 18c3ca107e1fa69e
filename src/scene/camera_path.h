// The shot's camera: a film camera (focal length and filmback in mm, horizontal fit) moving along
// keyframes of position, aim (a look-at point or Euler rotation) and focal length, interpolated C1
// (Catmull-Rom tangents on a Hermite curve, non-uniform in frame spacing) at exact frame times;
// or carried by an animated node (a match-move's glTF camera) sampled at exact times.
#pragma once
#include "base/math.h"
#include "scene/animated_node.h"
#include "scene/frame_rate.h"
#include <memory>
#include <vector>

namespace kao {

struct CameraKey {
    double frame = 0;
    Vec3d position{0, 0, 5};
    Vec3d look_at{0, 0, 0};        // used when the path aims by look-at
    Vec3d rotation_deg{0, 0, 0};   // used when the path aims by rotation: Euler, degrees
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

// The order in which rotation keys' Euler angles turn the camera (each about a world axis):
// XYZ about X first, then Y, then Z (the shot file's rotation_deg); ZXY about Z (roll) first,
// then X (tilt), then Y (pan): Nuke's default, which .chan files use.
enum class EulerOrder { XYZ, ZXY };

// A camera carried by a node of an animated hierarchy (a glTF camera node): its world transform
// at (frame - start_frame) / fps seconds, scale removed (glTF: the view ignores scale), and a
// fixed lens.
struct NodeCamera {
    std::vector<AnimatedNode> chain;  // the camera's node, then its parent, ... up to the root
    double start_frame = 1;           // the shot frame at time 0 of the animation
    FrameRate rate;
    double focal_mm = 35;
};

class CameraPath {
public:
    enum class Aim { LookAt, Rotation };

    CameraPath() = default;
    CameraPath(std::vector<CameraKey> keys, Aim aim, double filmback_w_mm, double filmback_h_mm,
               EulerOrder order = EulerOrder::XYZ);
    CameraPath(NodeCamera camera, double filmback_w_mm, double filmback_h_mm);

    CameraState at(double frame) const;
    // The keys of a keyed path (none when the camera is a node's).
    const std::vector<CameraKey>& keys() const { return keys_; }
    Aim aim() const { return aim_; }

private:
    std::vector<CameraKey> keys_;  // sorted by frame, at least one, unless node_ is set
    Aim aim_ = Aim::LookAt;
    EulerOrder order_ = EulerOrder::XYZ;
    std::shared_ptr<const NodeCamera> node_;
    double filmback_w_ = 36, filmback_h_ = 24;
};

// The focal length (mm) at which a filmback side of `filmback_mm` spans `fov_deg` degrees.
double focal_for_fov(double fov_deg, double filmback_mm);

// The camera-to-world matrix of a camera at `eye` looking at `target`, world +Y up, rolled.
Mat4d look_at_matrix(const Vec3d& eye, const Vec3d& target, double roll_deg);

}  // namespace kao
