// SkyEmitter: directions about the shading normal from a defensive mixture: a quarter uniform
// over the hemisphere, the rest cosine-weighted. The cosine part cancels a Lambert shader's cosine;
// the uniform part bounds the weight L / pdf (by 8 L), so shaders whose lighting does not fall to
// zero at the horizon (the skin's wrap) do not make fireflies from grazing samples.
#include "render/sky_emitter.h"
#include "render/sampling.h"

namespace kao {

namespace {
constexpr float kUniformShare = 0.25f;
}

SkyEmitter::SkyEmitter(const Vec3f& radiance, bool visible, int n) : radiance_(radiance), visible_(visible) {
    samples = n;
}

LightSample SkyEmitter::sample(const Vec3f&, const Vec3f& n, const Vec2f& u) const {
    LightSample s;
    s.distance = INFINITY;
    if (u.x < kUniformShare) {
        const Vec3f local = uniform_cone(Vec2f(u.x / kUniformShare, u.y), 0.0f);
        Vec3f t, b;
        orthonormal_frame(n, t, b);
        s.wi = t * local.x + b * local.y + n * local.z;
    } else {
        s.wi = cosine_hemisphere(Vec2f((u.x - kUniformShare) / (1.0f - kUniformShare), u.y), n);
    }
    s.pdf = pdf(Vec3f(0.0f), n, s.wi);
    if (s.pdf > 0.0f) s.weight = radiance_ / s.pdf;  // else weight zero: the horizon itself
    return s;
}

float SkyEmitter::pdf(const Vec3f&, const Vec3f& n, const Vec3f& wi) const {
    const float c = wi.dot(n);
    if (c <= 0.0f) return 0.0f;
    return kUniformShare / (2.0f * float(kPi)) + (1.0f - kUniformShare) * c / float(kPi);
}

}  // namespace kao
