// Small math aliases over Imath, shared by every layer. Surface construction is in double,
// tessellated geometry and rendering in float (docs/ARCHITECTURE.md: Numbers).
#pragma once
#include <Imath/ImathMatrix.h>
#include <Imath/ImathVec.h>
#include <Imath/ImathBox.h>
#include <cmath>

namespace kao {

using Vec2d = Imath::V2d;
using Vec3d = Imath::V3d;
using Vec2f = Imath::V2f;
using Vec3f = Imath::V3f;
using Mat4d = Imath::M44d;
using Box3d = Imath::Box3d;

constexpr double kPi = 3.14159265358979323846;

// Degrees to radians and back, always in this order of operations (deg * kPi / 180, which can
// differ in the last bit from deg * (kPi / 180)), so that a conversion gives the same bits everywhere.
constexpr double radians(double deg) { return deg * kPi / 180; }
constexpr double degrees(double rad) { return rad * 180 / kPi; }

inline Vec3f to_float(const Vec3d& v) { return Vec3f(float(v.x), float(v.y), float(v.z)); }

// Imath multiplies row vectors (p * M); these say which kind of thing is transformed.
inline Vec3d transform_point(const Mat4d& m, const Vec3d& p) {
    Vec3d r;
    m.multVecMatrix(p, r);
    return r;
}
inline Vec3d transform_direction(const Mat4d& m, const Vec3d& d) {
    Vec3d r;
    m.multDirMatrix(d, r);
    return r;
}

// The vector v turned about the unit axis a by `angle` radians, right-handed (Rodrigues).
inline Vec3d rotate_about(const Vec3d& v, const Vec3d& a, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return v * c + a.cross(v) * s + a * (a.dot(v) * (1 - c));
}

}  // namespace kao
