// Camera path interpolation: cubic Hermite with Catmull-Rom tangents per channel (C1); a node
// camera's world transform with its scale taken out.
#include "scene/camera_path.h"
#include <algorithm>

namespace kao {

namespace {

// Hermite interpolation of one channel over keys, tangents from neighbours (non-uniform
// Catmull-Rom); one-sided at the ends; constant outside the keyed range.
template <class T, class Get>
T hermite(const std::vector<CameraKey>& k, double f, Get get) {
    if (k.size() == 1 || f <= k.front().frame) return get(k.front());
    if (f >= k.back().frame) return get(k.back());
    // The span [k[i], k[i + 1]) holding f (match-moves key every frame: search, not scan).
    const size_t i = size_t(std::upper_bound(k.begin(), k.end(), f,
                                             [](double t, const CameraKey& key) { return t < key.frame; }) -
                            k.begin()) - 1;
    auto tangent = [&](size_t j) {
        const size_t a = j > 0 ? j - 1 : j, b = j + 1 < k.size() ? j + 1 : j;
        return (get(k[b]) - get(k[a])) * (1.0 / (k[b].frame - k[a].frame));
    };
    const double t0 = k[i].frame, t1 = k[i + 1].frame, h = t1 - t0, s = (f - t0) / h;
    const double s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    return get(k[i]) * h00 + tangent(i) * (h10 * h) + get(k[i + 1]) * h01 + tangent(i + 1) * (h11 * h);
}

Mat4d axis_rotation(const Vec3d& axis, double deg) {
    return Imath::Quatd().setAxisAngle(axis, radians(deg)).toMatrix44();
}

Mat4d rotation_matrix(const Vec3d& deg, EulerOrder order) {
    if (order == EulerOrder::ZXY)  // row vectors: the first turn is the leftmost factor
        return axis_rotation(Vec3d(0, 0, 1), deg.z) * axis_rotation(Vec3d(1, 0, 0), deg.x) *
               axis_rotation(Vec3d(0, 1, 0), deg.y);
    Mat4d m;
    m.rotate(Vec3d(deg.x, deg.y, deg.z) * (kPi / 180.0));  // Imath: X, then Y, then Z
    return m;
}

// A node's world transform as a camera placement: the view direction (-Z) and up (+Y) kept, the
// scale and any shear removed, right-handed.
Mat4d without_scale(const Mat4d& world) {
    const auto row = [&world](int i) { return Vec3d(world[i][0], world[i][1], world[i][2]); };
    const auto unit = [](const Vec3d& v, const Vec3d& fallback) { return v.length() > 0 ? v.normalized() : fallback; };
    const Vec3d back = unit(row(2), Vec3d(0, 0, 1));
    const Vec3d up = unit(row(1) - back * row(1).dot(back), std::abs(back.y) < 0.9 ? Vec3d(0, 1, 0) : Vec3d(1, 0, 0));
    const Vec3d right = up.cross(back);
    return Mat4d(right.x, right.y, right.z, 0, up.x, up.y, up.z, 0, back.x, back.y, back.z, 0,  //
                 world[3][0], world[3][1], world[3][2], 1);
}

}  // namespace

CameraPath::CameraPath(std::vector<CameraKey> keys, Aim aim, double fw, double fh, EulerOrder order)
    : keys_(std::move(keys)), aim_(aim), order_(order), filmback_w_(fw), filmback_h_(fh) {
    std::stable_sort(keys_.begin(), keys_.end(),
                     [](const CameraKey& a, const CameraKey& b) { return a.frame < b.frame; });
}

CameraPath::CameraPath(NodeCamera camera, double fw, double fh)
    : aim_(Aim::Rotation), node_(std::make_shared<const NodeCamera>(std::move(camera))), filmback_w_(fw),
      filmback_h_(fh) {}

double focal_for_fov(double fov_deg, double filmback_mm) {
    return filmback_mm / (2 * std::tan(radians(fov_deg) / 2));
}

Mat4d look_at_matrix(const Vec3d& eye, const Vec3d& target, double roll_deg) {
    Vec3d back = (eye - target);
    back = back.length() > 0 ? back.normalized() : Vec3d(0, 0, 1);
    Vec3d up(0, 1, 0);
    if (std::abs(back.dot(up)) > 0.999999) up = Vec3d(0, 0, -1);
    Vec3d right = up.cross(back).normalized();
    up = back.cross(right);
    const double r = radians(roll_deg), c = std::cos(r), s = std::sin(r);
    const Vec3d x = right * c + up * s, y = up * c - right * s;
    return Mat4d(x.x, x.y, x.z, 0, y.x, y.y, y.z, 0, back.x, back.y, back.z, 0, eye.x, eye.y, eye.z, 1);
}

CameraState CameraPath::at(double frame) const {
    CameraState s;
    s.filmback_w_mm = filmback_w_;
    s.filmback_h_mm = filmback_h_;
    if (node_) {
        s.focal_mm = node_->focal_mm;
        s.camera_to_world = without_scale(world_at(node_->chain, node_->rate.seconds(frame - node_->start_frame)));
        return s;
    }
    s.focal_mm = hermite<double>(keys_, frame, [](const CameraKey& k) { return k.focal_mm; });
    const Vec3d eye = hermite<Vec3d>(keys_, frame, [](const CameraKey& k) { return k.position; });
    if (aim_ == Aim::LookAt) {
        const Vec3d target = hermite<Vec3d>(keys_, frame, [](const CameraKey& k) { return k.look_at; });
        const double roll = hermite<double>(keys_, frame, [](const CameraKey& k) { return k.roll_deg; });
        s.camera_to_world = look_at_matrix(eye, target, roll);
    } else {
        const Vec3d rot = hermite<Vec3d>(keys_, frame, [](const CameraKey& k) { return k.rotation_deg; });
        s.camera_to_world = rotation_matrix(rot, order_);
        s.camera_to_world[3][0] = eye.x;
        s.camera_to_world[3][1] = eye.y;
        s.camera_to_world[3][2] = eye.z;
    }
    return s;
}

}  // namespace kao
