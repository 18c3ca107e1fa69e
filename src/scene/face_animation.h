// FaceAnimation [S5.3]: what a shot does with a face over time: keyframed expression weights
// (hold, linear, smooth or C1 curve per key), a speech track of visemes turned into overlapping
// weights (co-articulation), a gaze that looks at the camera or a point, and a capture take
// (scene/capture_take: ARKit weights driving the arkit/<name> expressions, the head's and eyes'
// turns). At any frame it gives the blend of expressions and the gaze target; the face is
// rebuilt from them by the same S3 procedure as the neutral face.
#pragma once
#include "expression/expression.h"
#include "scene/capture_take.h"
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace kao {

enum class KeyInterpolation { Hold, Linear, Smooth, Curve };

struct WeightKey {
    double frame = 0;
    double weight = 0;
    KeyInterpolation interpolation = KeyInterpolation::Smooth;  // toward the next key
};

// One expression's weight over time: keys in increasing frame order; before the first and after
// the last key the weight holds.
struct WeightChannel {
    std::string expression;
    std::vector<WeightKey> keys;
    double at(double frame) const;
};

// The speech track: visemes at frames. Each viseme's expression rises to weight 1 at its frame
// and falls back, over at most `ramp` frames on either side and never past its neighbours'
// frames, so neighbouring visemes overlap (co-articulation).
struct VisemeKey {
    double frame = 0;
    std::string viseme;  // see viseme_expression
};
// The library expression of a viseme ("a" -> "vowel_a", "m"/"b"/"p" -> "closed_mbp"; "-" rest:
// none); empty if the viseme is not in the table.
std::optional<std::string> viseme_expression(const std::string& viseme);
const std::vector<std::string>& viseme_names();

struct GazeKey {
    double frame = 0;
    bool at_camera = true;
    Vec3d point;  // world, when not at the camera
};

struct FaceAnimation {
    std::map<std::string, Expression> expressions;  // every expression the channels and speech name
    std::vector<WeightChannel> channels;
    std::vector<VisemeKey> speech;
    double speech_ramp = 5;         // frames
    std::vector<GazeKey> gaze;      // empty: the expressions' own eye angles
    std::optional<ShotTake> take;   // a capture's weights and turns
    // Expression weights at a frame: keyed channels plus speech plus the take's curves (each
    // adds to the others under the same expression name).
    std::map<std::string, double> weights_at(double frame) const;
    // The same as a blend of the loaded expressions (what posed_input takes).
    std::vector<WeightedExpression> blend_at(double frame) const;
    // The gaze target at a frame (world), given the camera's position then; none without gaze.
    std::optional<Vec3d> gaze_target(double frame, const Vec3d& camera_position) const;
    // The take's head and eye turns at a frame; none without a take.
    std::optional<CaptureAngles> take_angles(double frame) const;
    // The eyes' turns a take adds at a frame (the head's left at 0): its eye curves less the gaze
    // its eyeLook* weights give through their expressions, so the eyes turn once, as recorded
    // (the eyeLook* expressions' skin motion, the lids following the eye, stays). None without a
    // take, or when the take records no eye turns (a glTF take): its eyeLook* weights turn them.
    std::optional<CaptureAngles> take_eye_turns(double frame) const;
};

// The eyes turned toward a target (face frame): yaw and pitch per eye, within the physiological
// range (45 degrees of yaw, 35 of pitch).
void look_at(FacePose& pose, const Eyeball eyes[2], const Vec3d& target_in_face);

}  // namespace kao
