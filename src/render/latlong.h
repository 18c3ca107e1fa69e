// The lat-long (equirectangular) mapping of environment images, Blender's in kao's world.
//
// kao's world is +Y up with faces looking along +Z (glTF's axes: Blender's glTF export turns its
// (x, y, z) into kao's (x, z, -y)). Blender's Environment Texture maps a Z-up direction b to
// u = 0.5 - atan2(b.y, b.x) / 2pi, v = 1 - acos(b.z) / pi (Cycles' direction_to_equirectangular,
// v up). In kao's axes and with t running down the rows:
//     s = 0.5 + atan2(z, x) / 2pi   (0 at the image's left edge, 1 at its right)
//     t = acos(y) / pi              (0 at the top row: straight up, +Y; 1 at the bottom row)
// so, left to right, the image wraps -X, -Z (s = 1/4), +X (the image centre), +Z (s = 3/4), -X.
// Seen from inside, the image is not mirrored: a camera looking along -Z (kao's usual camera in
// front of a face) sees the image's left quarter ahead of it, +X to its right. An HDR placed
// the same in Blender (no Mapping node) lines up with kao at rotation 0.
#pragma once
#include "base/math.h"
#include <algorithm>
#include <cmath>

namespace kao {

// (s, t) in [0, 1]^2 of a unit direction in the image's own frame.
inline Vec2f latlong_coordinates(const Vec3f& d) {
    const float s = 0.5f + std::atan2(d.z, d.x) / (2.0f * float(kPi));
    const float t = std::acos(std::clamp(d.y, -1.0f, 1.0f)) / float(kPi);
    return Vec2f(std::clamp(s, 0.0f, 1.0f), t);
}

// The unit direction at (s, t); theta = pi t from +Y, phi = 2pi (s - 1/2) from +X toward +Z.
inline Vec3f latlong_direction(const Vec2f& st) {
    const float theta = float(kPi) * st.y, phi = 2.0f * float(kPi) * (st.x - 0.5f);
    const float sin_theta = std::sin(theta);
    return Vec3f(sin_theta * std::cos(phi), std::cos(theta), sin_theta * std::sin(phi));
}

}  // namespace kao
