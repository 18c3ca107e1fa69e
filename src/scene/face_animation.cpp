// FaceAnimation: channel interpolation, the speech track's overlapping weights, gaze.
#include "scene/face_animation.h"
#include <algorithm>
#include <cmath>

namespace kao {

namespace {

double smooth(double t) { return t * t * (3 - 2 * t); }

// A non-uniform Catmull-Rom tangent (weight per frame) at key k.
double tangent(const std::vector<WeightKey>& k, size_t i) {
    if (i == 0 || i + 1 >= k.size()) return 0;  // the ends of a curve come to rest
    return (k[i + 1].weight - k[i - 1].weight) / (k[i + 1].frame - k[i - 1].frame);
}

}  // namespace

double WeightChannel::at(double frame) const {
    if (keys.empty()) return 0;
    if (frame <= keys.front().frame) return keys.front().weight;
    if (frame >= keys.back().frame) return keys.back().weight;
    size_t i = 0;
    while (i + 2 < keys.size() && keys[i + 1].frame <= frame) ++i;
    const WeightKey &a = keys[i], &b = keys[i + 1];
    const double h = b.frame - a.frame, t = (frame - a.frame) / h;
    switch (a.interpolation) {
        case KeyInterpolation::Hold: return a.weight;
        case KeyInterpolation::Linear: return a.weight + (b.weight - a.weight) * t;
        case KeyInterpolation::Smooth: return a.weight + (b.weight - a.weight) * smooth(t);
        case KeyInterpolation::Curve: {  // cubic Hermite, C1 through the keys
            const double t2 = t * t, t3 = t2 * t;
            return (2 * t3 - 3 * t2 + 1) * a.weight + (t3 - 2 * t2 + t) * h * tangent(keys, i) +
                   (-2 * t3 + 3 * t2) * b.weight + (t3 - t2) * h * tangent(keys, i + 1);
        }
    }
    return a.weight;
}

const std::vector<std::string>& viseme_names() {
    static const std::vector<std::string> names = {"a", "i", "u", "e", "o", "m", "b", "p", "-"};
    return names;
}

std::optional<std::string> viseme_expression(const std::string& v) {
    if (v == "a" || v == "i" || v == "u" || v == "e" || v == "o") return "vowel_" + v;
    if (v == "m" || v == "b" || v == "p") return std::string("closed_mbp");
    if (v == "-") return std::string();
    return std::nullopt;
}

std::map<std::string, double> FaceAnimation::weights_at(double frame) const {
    std::map<std::string, double> w;
    for (const WeightChannel& c : channels) w[c.expression] += c.at(frame);
    for (size_t i = 0; i < speech.size(); ++i) {
        const std::string e = viseme_expression(speech[i].viseme).value_or("");
        if (e.empty()) continue;
        const double f = speech[i].frame;
        const double in = i > 0 ? std::min(speech_ramp, f - speech[i - 1].frame) : speech_ramp;
        const double out = i + 1 < speech.size() ? std::min(speech_ramp, speech[i + 1].frame - f) : speech_ramp;
        double bump = 0;
        if (frame > f - in && frame <= f) bump = smooth((frame - (f - in)) / in);
        else if (frame > f && frame < f + out) bump = smooth(1 - (frame - f) / out);
        if (bump > 0) w[e] += bump;
    }
    if (take) {
        const CaptureSample s = take->at(frame);
        for (size_t k : take->driven) w[arkit_expression_name(k)] += s.weights[k];
    }
    return w;
}

std::vector<WeightedExpression> FaceAnimation::blend_at(double frame) const {
    std::vector<WeightedExpression> blend;
    for (const auto& [name, w] : weights_at(frame)) blend.push_back({&expressions.at(name), w});
    return blend;
}

std::optional<Vec3d> FaceAnimation::gaze_target(double frame, const Vec3d& camera_position) const {
    if (gaze.empty()) return std::nullopt;
    auto point = [&](const GazeKey& k) { return k.at_camera ? camera_position : k.point; };
    if (frame <= gaze.front().frame) return point(gaze.front());
    if (frame >= gaze.back().frame) return point(gaze.back());
    size_t i = 0;
    while (i + 2 < gaze.size() && gaze[i + 1].frame <= frame) ++i;
    const double t = smooth((frame - gaze[i].frame) / (gaze[i + 1].frame - gaze[i].frame));
    return point(gaze[i]) * (1 - t) + point(gaze[i + 1]) * t;
}

std::optional<CaptureAngles> FaceAnimation::take_angles(double frame) const {
    if (!take) return std::nullopt;
    return take->at(frame).angles;
}

std::optional<CaptureAngles> FaceAnimation::take_eye_turns(double frame) const {
    if (!take || !take->take->records_eyes) return std::nullopt;
    const CaptureSample s = take->at(frame);
    CaptureAngles turns;
    for (int k = 0; k < 2; ++k) {
        turns.eye_yaw_deg[k] = s.angles.eye_yaw_deg[k];
        turns.eye_pitch_deg[k] = s.angles.eye_pitch_deg[k];
    }
    for (size_t c : take->driven) {
        if (arkit_shape_names()[c].rfind("eyeLook", 0) != 0) continue;
        const FacePose& gaze = expressions.at(arkit_expression_name(c)).pose;
        for (int k = 0; k < 2; ++k) {
            turns.eye_yaw_deg[k] -= s.weights[c] * gaze.eye_yaw_deg[k];
            turns.eye_pitch_deg[k] -= s.weights[c] * gaze.eye_pitch_deg[k];
        }
    }
    return turns;
}

void look_at(FacePose& pose, const Eyeball eyes[2], const Vec3d& target) {
    for (int k = 0; k < 2; ++k) {
        const Vec3d d = (target - eyes[k].center).normalized();
        pose.eye_yaw_deg[k] = std::clamp(degrees(std::atan2(d.x, d.z)), -45.0, 45.0);
        pose.eye_pitch_deg[k] = std::clamp(degrees(std::asin(std::clamp(d.y, -1.0, 1.0))), -35.0, 35.0);
    }
}

}  // namespace kao
