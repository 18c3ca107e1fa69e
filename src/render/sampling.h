// Sampling warps shared by the integrator and the emitters: [0, 1)^2 to directions and points.
#pragma once
#include "base/math.h"
#include <algorithm>
#include <cmath>

namespace kao {

// A right-handed orthonormal frame (t, b, n) around unit n (Duff et al. 2017, branchless).
inline void orthonormal_frame(const Vec3f& n, Vec3f& t, Vec3f& b) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z), c = n.x * n.y * a;
    t = Vec3f(1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x);
    b = Vec3f(c, sign + n.y * n.y * a, -n.y);
}

// Local direction (z up) uniformly distributed over the cone cos(theta) >= cos_max.
inline Vec3f uniform_cone(const Vec2f& u, float cos_max) {
    const float c = 1.0f - u.x * (1.0f - cos_max);
    const float s = std::sqrt(std::max(0.0f, 1.0f - c * c)), phi = 2.0f * float(kPi) * u.y;
    return Vec3f(s * std::cos(phi), s * std::sin(phi), c);
}

// World direction around unit n distributed as cos(theta) / pi.
inline Vec3f cosine_hemisphere(const Vec2f& u, const Vec3f& n) {
    const float r = std::sqrt(u.x), phi = 2.0f * float(kPi) * u.y;
    const float x = r * std::cos(phi), y = r * std::sin(phi), z = std::sqrt(std::max(0.0f, 1.0f - u.x));
    Vec3f t, b;
    orthonormal_frame(n, t, b);
    return t * x + b * y + n * z;
}

}  // namespace kao
