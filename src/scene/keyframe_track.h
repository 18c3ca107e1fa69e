// KeyframeTrack: one animated value sampled as a glTF 2.0 animation sampler is (STEP, LINEAR or
// CUBICSPLINE over key times in seconds), for vectors (translation, scale) and unit quaternions
// (rotation: LINEAR is the shortest-path slerp, CUBICSPLINE is renormalised), held before the
// first key and after the last. io/gltf_camera fills it from a file's sampler.
#pragma once
#include <array>
#include <vector>

namespace kao {

enum class TrackInterpolation { Step, Linear, CubicSpline };

struct KeyframeTrack {
    TrackInterpolation interpolation = TrackInterpolation::Linear;
    bool rotation = false;      // values are quaternions (x, y, z, w), else 3-vectors
    std::vector<double> times;  // seconds, strictly increasing; empty: the track is not animated
    // width() numbers per key; CUBICSPLINE: 3 * width() per key (in-tangent, value, out-tangent),
    // as glTF stores them.
    std::vector<double> values;

    int width() const { return rotation ? 4 : 3; }
    bool animated() const { return !times.empty(); }
    // The value at time t; quaternions come back unit length. Requires animated().
    std::array<double, 4> at(double t) const;
};

}  // namespace kao
