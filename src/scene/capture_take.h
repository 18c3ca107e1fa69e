// CaptureTake: a face capture's samples over time, as an ARKit face tracker records them (Live
// Link Face's CSV, a glTF animation of ARKit-named morph weights: io/capture_take_file,
// io/gltf_take): per sample the 52 ARKit blendshape weights, the head's turn and each eye's
// yaw and pitch. sample(seconds) interpolates linearly between samples and holds the first and
// last outside them. ShotTake places a take on a shot's frames [S5.3: the weights of a frame,
// here from a performance instead of keys].
#pragma once
#include "scene/frame_rate.h"
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace kao {

constexpr size_t kArkitShapeCount = 52;

// ARKit's 52 blendshape names in kao's form (ARKit's camelCase: "eyeBlinkLeft"; Left and Right
// are the subject's), in ARKit's documented order.
const std::array<std::string, kArkitShapeCount>& arkit_shape_names();
// The index of a name in that list (kao's form), or -1.
int arkit_shape_index(const std::string& name);
// The expression a curve drives in a face's expression folder: "arkit/<name>".
std::string arkit_expression_name(size_t shape);
// The other way: an expression's name without the "arkit/" folder ("arkit/jawOpen": "jawOpen"),
// any other name as it is; the name ARKit-aware tools give a morph target.
std::string without_arkit_folder(const std::string& expression);
// The one curve kao has no shape for (no tongue): ignored.
constexpr const char* kArkitTongueOut = "tongueOut";

// The head's and the eyes' turns in kao's face frame, degrees: yaw toward the subject's left
// (about +Y), pitch up, roll about the face's forward axis (+Z, right-handed: the subject's
// left side up). Eye index 0 is the subject's left eye (as FacePose).
struct CaptureAngles {
    double head_yaw_deg = 0, head_pitch_deg = 0, head_roll_deg = 0;
    double eye_yaw_deg[2] = {0, 0};
    double eye_pitch_deg[2] = {0, 0};
};

struct CaptureSample {
    double seconds = 0;  // on the take's own clock (see CaptureTake::clock)
    std::array<double, kArkitShapeCount> weights{};
    CaptureAngles angles;
};

struct CaptureTake {
    // What the sample times count from: seconds since midnight of the SMPTE timecode (a Live
    // Link Face CSV), or seconds from the shot's first frame (a glTF animation).
    enum class Clock { TimeOfDay, ShotStart };
    std::string file;  // for messages
    Clock clock = Clock::TimeOfDay;
    std::vector<CaptureSample> samples;                 // times strictly increasing, at least one
    std::array<bool, kArkitShapeCount> has_curve{};     // which weights the file records
    bool records_eyes = false;  // the file records the eyes' turns (Live Link Face does, glTF not)
    double start() const { return samples.front().seconds; }
    double end() const { return samples.back().seconds; }
    // Linear between the neighbouring samples; the first or last sample outside them.
    CaptureSample sample(double seconds) const;
};

// A take on a shot's frames: frame f is at take time origin + (f - first_frame) / the shot's fps, sampled
// at every frame and motion-blur time.
struct ShotTake {
    std::shared_ptr<const CaptureTake> take;
    double origin_seconds = 0;  // the take time of the shot's first frame
    int first_frame = 1;
    FrameRate shot_rate;
    std::vector<size_t> driven;  // the curves whose arkit/<name> expression the face loaded
    double seconds_at(double frame) const { return origin_seconds + shot_rate.seconds(frame - first_frame); }
    CaptureSample at(double frame) const { return take->sample(seconds_at(frame)); }
};

}  // namespace kao
