// Shutter: when a frame's shutter is open, in frames, from the shot's MotionBlur: centred on the
// frame (frame - s/2 .. frame + s/2) or opening on it (frame .. frame + s), s the shutter as a
// fraction of a frame (0.5: a 180 degree shutter). The scene is evaluated at `steps` evenly
// spaced times from open to close (Embree's time steps); a ray's time in [0, 1] maps linearly
// onto [open, close], and between two steps everything moves linearly, as Embree moves vertices.
#pragma once
#include "scene/shot.h"
#include <algorithm>
#include <cmath>

namespace kao {

struct Shutter {
    double open = 0, close = 0;  // frames
    int steps = 1;

    double length() const { return close - open; }
    bool blurs() const { return close > open; }
    double step_time(int k) const { return steps < 2 ? open : open + length() * k / (steps - 1); }
    // The ray time (0 open .. 1 close) of a time inside the shutter; 0 when it does not blur.
    float ray_time(double frame) const { return blurs() ? float((frame - open) / length()) : 0.0f; }
};

inline Shutter shutter_of(const MotionBlur& blur, double frame) {
    if (!(blur.shutter > 0)) return {frame, frame, 1};
    const double open = blur.centered ? frame - 0.5 * blur.shutter : frame;
    return {open, open + blur.shutter, std::max(2, blur.steps)};
}

// Where a ray time falls among `steps` evenly spaced time steps: the segment's first step and
// the fraction of the way to the next (Embree's own split: step = floor(time * (steps - 1))).
struct TimeSegment {
    size_t step = 0;
    float t = 0;
};
inline TimeSegment time_segment(float time, size_t steps) {
    if (steps < 2) return {};
    const float f = std::clamp(time, 0.0f, 1.0f) * float(steps - 1);
    const size_t k = std::min(size_t(f), steps - 2);
    return {k, f - float(k)};
}

}  // namespace kao
