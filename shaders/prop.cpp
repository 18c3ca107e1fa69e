// Prop: Lambert scaled by the light the specular lobe lets through, plus the lobe.
#include "shaders/prop.h"

namespace kao {

Vec3f PropShader::scatter(const ShadingPoint& sp, const Vec3f& wi, const Vec3f& wo) const {
    const float c = sp.n.dot(wi);
    if (c <= 0.0f) return Vec3f(0.0f);
    if (specular_.f0 <= 0.0f) return albedo_ * (c / float(kPi));
    const float transmitted = 1.0f - specular_.fresnel(c);
    return albedo_ * (c * transmitted / float(kPi)) + Vec3f(specular_.scatter(sp.n, wi, wo));
}

}  // namespace kao
