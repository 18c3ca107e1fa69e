// FaceInstance: a face placed in a shot: the face made from its file (face/made_face), where it
// stands, how its skin is shaded, and what moves it. Every frame's surface is the face's neutral
// build or a rebuild of it posed by the animation [S3, S5.3].
#pragma once
#include "face/made_face.h"
#include "face/photo_choice.h"
#include "scene/camera_path.h"
#include "scene/face_animation.h"
#include <memory>
#include <string>

namespace kao {

// How a face's skin is shaded: `photo` shows the projected photo as it is (the paper's look,
// unlit); `lit` uses it as the albedo under the shot's lights. The photo's own baked shading
// stays in the albedo either way.
enum class SkinShading { Lit, Photo };

struct FaceInstance {
    FaceInstance(std::string id, std::shared_ptr<const MadeFace> face);

    std::string id;
    std::shared_ptr<const MadeFace> face;  // never null
    Mat4d transform;                       // face to world
    SkinShading skin = SkinShading::Lit;
    // Expressions, speech, gaze and a capture take over the shot [S5.3]; null: the face holds
    // still, neutral.
    std::shared_ptr<const FaceAnimation> animation;
    // A surface shown as it is in place of the face's own (an inspected build, a posed preview):
    // null for a shot's faces.
    std::shared_ptr<const FaceSurface> shown;
    // The photo choice [S4.8] when the caller has one for this face (kao edit keeps its fitted
    // head's while points move); null: the binding makes it from the skin as photographed.
    std::shared_ptr<const PhotoChoice> photo_choice;

    const FaceDescription& description() const { return face->description; }
    const PhotoReconstruction& reconstruction() const { return face->reconstruction; }
    // The surface the photos are projected from: the shown one, else the neutral build.
    const std::shared_ptr<const FaceSurface>& photographed() const { return shown ? shown : face->neutral; }
};

// The face's place at a frame: its transform after the take's head turn about the neck (the
// face, its eyeballs and teeth turn together), or the transform alone.
Mat4d face_transform_at(const FaceInstance& face, double frame);
// The face's surface at a frame: as shown, as animated, or neutral.
std::shared_ptr<const FaceSurface> face_at(const FaceInstance& face, const CameraPath& camera, double frame);

}  // namespace kao
