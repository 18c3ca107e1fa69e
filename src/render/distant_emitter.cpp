// DistantEmitter: uniform sampling of the cone. Its radiance is irradiance / solid angle, the
// pdf is 1 / solid angle, so every sample weighs the light's irradiance.
#include "render/distant_emitter.h"
#include "render/sampling.h"
#include <cmath>

namespace kao {

DistantEmitter::DistantEmitter(const Vec3f& toward, const Vec3f& irradiance, float angle_rad, int n)
    : axis_(toward.normalized()), irradiance_(irradiance), cos_max_(std::cos(0.5f * angle_rad)) {
    orthonormal_frame(axis_, t_, b_);
    samples = n;
}

LightSample DistantEmitter::sample(const Vec3f&, const Vec3f&, const Vec2f& u) const {
    LightSample s;
    s.distance = INFINITY;
    s.weight = irradiance_;
    if (cos_max_ >= 1.0f) {
        s.wi = axis_;
        s.delta = true;
        return s;
    }
    const Vec3f local = uniform_cone(u, cos_max_);
    s.wi = (t_ * local.x + b_ * local.y + axis_ * local.z).normalized();
    s.pdf = 1.0f / (2.0f * float(kPi) * (1.0f - cos_max_));
    return s;
}

}  // namespace kao
