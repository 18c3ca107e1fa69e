// Test support: the synthetic head and its photos.
#include "support/synthetic_face.h"
#include "face/face_layout.h"
#include "face/landmarks.h"
#include "face/photo_reconstruction.h"
#include <cmath>

namespace kao::test {

Vec3d synthetic_head_point(double u, double w) {
    const double lat = kPi * (0.5 - 0.8 * w), t = face_angle(u);
    Vec3d p(0.075 * std::cos(lat) * std::sin(t), 0.12 * std::sin(lat), 0.095 * std::cos(lat) * std::cos(t));
    const double nose = std::exp(-std::pow((w - 0.45) / 0.05, 2) - std::pow(t / 0.15, 2));
    p.z += 0.02 * nose;
    return p;
}

std::map<std::string, Vec3d> synthetic_landmarks() {
    std::map<std::string, Vec3d> world;
    for (const auto& [name, uw] : face_layout().node) world[name] = synthetic_head_point(uw.x, uw.y);
    return world;
}

FacePhotos photos_of(const std::map<std::string, Vec3d>& world) {
    FacePhotos ph;
    ph.front.calibration = PhotoCalibration{0.0005, Vec2d(500, 500)};
    ph.side.calibration = PhotoCalibration{0.0005, Vec2d(500, 500)};
    for (const Landmark& l : landmark_table()) {
        const Vec3d& p = world.at(l.name);
        if (l.on_front) ph.front.points[l.name] = Vec2d(500 + p.x / 0.0005, 500 - p.y / 0.0005);
        if (l.on_side && l.side != Side::Left) ph.side.points[l.name] = Vec2d(500 + p.z / 0.0005, 500 - p.y / 0.0005);
    }
    return ph;
}

FaceBuildInput synthetic_face_input() {
    return FaceBuildInput(reconstruct_points(photos_of(synthetic_landmarks()), "face.json").points);
}

FaceBuildInput opened_synthetic_face_input() {
    FaceBuildInput in = synthetic_face_input();
    in.params.lids.upper_deg = 20;
    in.params.lids.lower_deg = 5;
    in.params.mouth.lips_part_deg = 6;
    return in;
}

}  // namespace kao::test
