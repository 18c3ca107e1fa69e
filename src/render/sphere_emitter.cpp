// SphereEmitter: the cone toward the sphere from p has sin(alpha) = r / d. Its 1 - cos(alpha) is
// computed as sin^2 / (1 + cos), which stays accurate for a small or distant sphere where
// cos(alpha) rounds to 1 in float. The sample's distance is to the near side of the sphere
// along wi.
#include "render/sphere_emitter.h"
#include "render/sampling.h"
#include <algorithm>
#include <cmath>

namespace kao {

namespace {
// The cone from p: its axis, distance to the centre and 1 - cos(half angle); false from inside.
struct Cone {
    Vec3f axis;
    float distance, one_minus_cos;
};
bool cone_toward(const Vec3f& center, float radius, const Vec3f& p, Cone& c) {
    const Vec3f to = center - p;
    c.distance = to.length();
    if (!(c.distance > radius)) return false;
    c.axis = to / c.distance;
    const float sin2 = (radius / c.distance) * (radius / c.distance);
    c.one_minus_cos = sin2 / (1.0f + std::sqrt(std::max(0.0f, 1.0f - sin2)));
    return c.one_minus_cos > 0.0f;
}
}  // namespace

SphereEmitter::SphereEmitter(const Vec3f& center, float radius, const Vec3f& radiance, int n)
    : center_(center), radius_(radius), radiance_(radiance) {
    samples = n;
}

LightSample SphereEmitter::sample(const Vec3f& p, const Vec3f&, const Vec2f& u) const {
    LightSample s;
    Cone c;
    if (!cone_toward(center_, radius_, p, c)) return s;
    // cos(theta) = 1 - u h uniformly in [cos(alpha), 1]; sin(theta) from u h (2 - u h), no cancellation.
    const float uh = u.x * c.one_minus_cos;
    const float cos_t = 1.0f - uh, sin_t = std::sqrt(std::max(0.0f, uh * (2.0f - uh)));
    const float phi = 2.0f * float(kPi) * u.y;
    Vec3f t, b;
    orthonormal_frame(c.axis, t, b);
    s.wi = (t * (sin_t * std::cos(phi)) + b * (sin_t * std::sin(phi)) + c.axis * cos_t).normalized();
    // The near intersection of the ray p + x wi with the sphere (the discriminant is >= 0 inside
    // the cone; clamped for rounding at its edge).
    const float along = c.distance * cos_t;
    const float disc = radius_ * radius_ - c.distance * c.distance * sin_t * sin_t;
    s.distance = std::max(0.0f, along - std::sqrt(std::max(0.0f, disc)));
    const float solid_angle = 2.0f * float(kPi) * c.one_minus_cos;
    s.pdf = 1.0f / solid_angle;
    s.weight = radiance_ * solid_angle;
    return s;
}

float SphereEmitter::pdf(const Vec3f& p, const Vec3f&, const Vec3f& wi) const {
    Cone c;
    if (!cone_toward(center_, radius_, p, c)) return 0.0f;
    if (1.0f - wi.dot(c.axis) > c.one_minus_cos) return 0.0f;
    return 1.0f / (2.0f * float(kPi) * c.one_minus_cos);
}

}  // namespace kao
