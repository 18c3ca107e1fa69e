// FaceInstance: the made face's place and surface at a frame (a capture take's head turn, the
// animation's posed rebuild).
#include "scene/face_instance.h"
#include "expression/expression.h"
#include "face/face_surface.h"
#include <stdexcept>

namespace kao {

FaceInstance::FaceInstance(std::string id_, std::shared_ptr<const MadeFace> face_)
    : id(std::move(id_)), face(std::move(face_)) {
    if (!face) throw std::logic_error("FaceInstance: no face");
}

namespace {

// The turn of a capture's head about `pivot` as a row-vector matrix (Imath's p * M): roll about
// the face's forward axis, then pitch up, then yaw toward the subject's left.
Mat4d head_turn(const CaptureAngles& a, const Vec3d& pivot) {
    const double deg = kPi / 180;
    auto turned = [&](const Vec3d& v) {
        const Vec3d rolled = rotate_about(v, Vec3d(0, 0, 1), a.head_roll_deg * deg);
        const Vec3d pitched = rotate_about(rolled, Vec3d(1, 0, 0), -a.head_pitch_deg * deg);  // +Z toward +Y
        return rotate_about(pitched, Vec3d(0, 1, 0), a.head_yaw_deg * deg);                    // +Z toward +X
    };
    Mat4d m;  // identity
    for (int i = 0; i < 3; ++i) {
        Vec3d axis(0.0);
        axis[i] = 1;
        const Vec3d row = turned(axis);
        for (int j = 0; j < 3; ++j) m[i][j] = row[j];
    }
    const Vec3d shift = pivot - turned(pivot);
    for (int j = 0; j < 3; ++j) m[3][j] = shift[j];
    return m;
}

}  // namespace

Mat4d face_transform_at(const FaceInstance& face, double frame) {
    const auto angles = face.animation ? face.animation->take_angles(frame) : std::nullopt;
    if (!angles) return face.transform;
    return head_turn(*angles, face.face->neck_pivot) * face.transform;
}

std::shared_ptr<const FaceSurface> face_at(const FaceInstance& face, const CameraPath& camera, double frame) {
    if (face.shown) return face.shown;
    if (!face.animation) return face.face->neutral;
    const FaceSurface& neutral = *face.face->neutral;
    const FaceAnimation& a = *face.animation;
    FaceBuildInput in = posed_input(face.face->input, neutral, a.blend_at(frame));
    const Vec3d eye_world = transform_point(camera.at(frame).camera_to_world, Vec3d(0.0));
    if (const auto target = a.gaze_target(frame, eye_world))
        look_at(in.pose, neutral.eyes, transform_point(face_transform_at(face, frame).inverse(), *target));
    if (const auto turns = a.take_eye_turns(frame)) {  // the capture's eye curves turn the eyes
        for (int k = 0; k < 2; ++k) {
            in.pose.eye_yaw_deg[k] += turns->eye_yaw_deg[k];
            in.pose.eye_pitch_deg[k] += turns->eye_pitch_deg[k];
        }
    }
    return std::make_shared<const FaceSurface>(build_face_surface(in));
}

}  // namespace kao
