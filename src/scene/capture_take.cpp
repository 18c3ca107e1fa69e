// CaptureTake: the ARKit name list and linear sampling between a take's samples.
#include "scene/capture_take.h"
#include <algorithm>

namespace kao {

const std::array<std::string, kArkitShapeCount>& arkit_shape_names() {
    static const std::array<std::string, kArkitShapeCount> names = {
        "eyeBlinkLeft",      "eyeLookDownLeft",    "eyeLookInLeft",      "eyeLookOutLeft",    "eyeLookUpLeft",
        "eyeSquintLeft",     "eyeWideLeft",        "eyeBlinkRight",      "eyeLookDownRight",  "eyeLookInRight",
        "eyeLookOutRight",   "eyeLookUpRight",     "eyeSquintRight",     "eyeWideRight",      "jawForward",
        "jawLeft",           "jawRight",           "jawOpen",            "mouthClose",        "mouthFunnel",
        "mouthPucker",       "mouthLeft",          "mouthRight",         "mouthSmileLeft",    "mouthSmileRight",
        "mouthFrownLeft",    "mouthFrownRight",    "mouthDimpleLeft",    "mouthDimpleRight",  "mouthStretchLeft",
        "mouthStretchRight", "mouthRollLower",     "mouthRollUpper",     "mouthShrugLower",   "mouthShrugUpper",
        "mouthPressLeft",    "mouthPressRight",    "mouthLowerDownLeft", "mouthLowerDownRight",
        "mouthUpperUpLeft",  "mouthUpperUpRight",  "browDownLeft",       "browDownRight",     "browInnerUp",
        "browOuterUpLeft",   "browOuterUpRight",   "cheekPuff",          "cheekSquintLeft",   "cheekSquintRight",
        "noseSneerLeft",     "noseSneerRight",     "tongueOut"};
    return names;
}

int arkit_shape_index(const std::string& name) {
    const auto& names = arkit_shape_names();
    const auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? -1 : int(it - names.begin());
}

namespace {
const std::string kArkitFolder = "arkit/";
}  // namespace

std::string arkit_expression_name(size_t shape) { return kArkitFolder + arkit_shape_names()[shape]; }

std::string without_arkit_folder(const std::string& expression) {
    return expression.rfind(kArkitFolder, 0) == 0 ? expression.substr(kArkitFolder.size()) : expression;
}

namespace {

double mix(double a, double b, double t) { return a + (b - a) * t; }

CaptureSample between(const CaptureSample& a, const CaptureSample& b, double seconds) {
    const double t = (seconds - a.seconds) / (b.seconds - a.seconds);
    CaptureSample s;
    s.seconds = seconds;
    for (size_t k = 0; k < kArkitShapeCount; ++k) s.weights[k] = mix(a.weights[k], b.weights[k], t);
    const CaptureAngles &p = a.angles, &q = b.angles;
    s.angles.head_yaw_deg = mix(p.head_yaw_deg, q.head_yaw_deg, t);
    s.angles.head_pitch_deg = mix(p.head_pitch_deg, q.head_pitch_deg, t);
    s.angles.head_roll_deg = mix(p.head_roll_deg, q.head_roll_deg, t);
    for (int e = 0; e < 2; ++e) {
        s.angles.eye_yaw_deg[e] = mix(p.eye_yaw_deg[e], q.eye_yaw_deg[e], t);
        s.angles.eye_pitch_deg[e] = mix(p.eye_pitch_deg[e], q.eye_pitch_deg[e], t);
    }
    return s;
}

}  // namespace

CaptureSample CaptureTake::sample(double seconds) const {
    if (seconds <= samples.front().seconds) return samples.front();
    if (seconds >= samples.back().seconds) return samples.back();
    const auto after = std::upper_bound(samples.begin(), samples.end(), seconds,
                                        [](double s, const CaptureSample& c) { return s < c.seconds; });
    return between(*(after - 1), *after, seconds);
}

}  // namespace kao
