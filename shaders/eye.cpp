// Eye: sclera, iris and pupil by the angle from the gaze axis, with a soft limbus; diffuse under
// the cornea's specular lobe (what the cornea reflects does not reach the iris).
#include "shaders/eye.h"
#include <algorithm>

namespace kao {

Vec3f EyeShader::albedo(const ShadingPoint& sp) const {
    const float a = sp.uw.x;
    if (a < look_.pupil_angle) return look_.pupil;
    const float limbus = std::clamp((a - look_.iris_angle) / 0.04f + 0.5f, 0.0f, 1.0f);
    return look_.iris * (1 - limbus) + look_.sclera * limbus;
}

Vec3f EyeShader::scatter(const ShadingPoint& sp, const Vec3f& wi, const Vec3f& wo) const {
    const float c = sp.n.dot(wi);
    if (c <= 0.0f) return Vec3f(0.0f);
    const float transmitted = 1.0f - look_.cornea.fresnel(c);
    return albedo(sp) * (c * transmitted / float(kPi)) + Vec3f(look_.cornea.scatter(sp.n, wi, wo));
}

}  // namespace kao
