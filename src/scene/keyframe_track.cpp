// KeyframeTrack sampling: glTF 2.0's interpolation (Appendix C of the specification) in double.
#include "scene/keyframe_track.h"
#include <algorithm>
#include <cmath>

namespace kao {

namespace {

using Value = std::array<double, 4>;

enum class Part { InTangent = 0, Key = 1, OutTangent = 2 };

// One of key i's numbers groups: its value, or (CUBICSPLINE) one of its tangents.
Value key_part(const KeyframeTrack& k, size_t i, Part part) {
    const size_t w = size_t(k.width());
    const bool cubic = k.interpolation == TrackInterpolation::CubicSpline;
    const size_t first = cubic ? (3 * i + size_t(part)) * w : i * w;
    Value v{0, 0, 0, 0};
    for (size_t c = 0; c < w; ++c) v[c] = k.values[first + c];
    return v;
}

Value normalized(Value q) {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (n == 0) return Value{0, 0, 0, 1};
    for (double& c : q) c /= n;
    return q;
}

Value mix(const Value& a, double wa, const Value& b, double wb) {
    Value r{};
    for (size_t c = 0; c < 4; ++c) r[c] = a[c] * wa + b[c] * wb;
    return r;
}

// Spherical linear interpolation along the shorter arc (q and -q are the same rotation).
Value slerp(Value a, Value b, double s) {
    a = normalized(a);
    b = normalized(b);
    double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    if (dot < 0) {
        for (double& c : b) c = -c;
        dot = -dot;
    }
    const double angle = std::acos(std::min(dot, 1.0));
    if (angle < 1e-9) return normalized(mix(a, 1 - s, b, s));  // (nearly) the same rotation
    const double sine = std::sin(angle);
    return mix(a, std::sin((1 - s) * angle) / sine, b, std::sin(s * angle) / sine);
}

// The cubic Hermite spline between keys i and i + 1 with the file's own tangents, which glTF
// stores per second (so they are scaled by the span's length).
Value cubic(const KeyframeTrack& k, size_t i, double s, double span) {
    const double s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    const Value p0 = key_part(k, i, Part::Key), m0 = key_part(k, i, Part::OutTangent);
    const Value p1 = key_part(k, i + 1, Part::Key), m1 = key_part(k, i + 1, Part::InTangent);
    Value r{};
    for (size_t c = 0; c < 4; ++c) r[c] = h00 * p0[c] + h10 * span * m0[c] + h01 * p1[c] + h11 * span * m1[c];
    return r;
}

}  // namespace

std::array<double, 4> KeyframeTrack::at(double t) const {
    const auto value = [this](size_t i) {
        const Value v = key_part(*this, i, Part::Key);
        return rotation ? normalized(v) : v;
    };
    if (t <= times.front()) return value(0);
    if (t >= times.back()) return value(times.size() - 1);
    const size_t i = size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
    const double span = times[i + 1] - times[i], s = (t - times[i]) / span;
    switch (interpolation) {
    case TrackInterpolation::Step: return value(i);
    case TrackInterpolation::Linear:
        return rotation ? slerp(value(i), value(i + 1), s) : mix(value(i), 1 - s, value(i + 1), s);
    case TrackInterpolation::CubicSpline: {
        const Value v = cubic(*this, i, s, span);
        return rotation ? normalized(v) : v;
    }
    }
    return value(i);
}

}  // namespace kao
