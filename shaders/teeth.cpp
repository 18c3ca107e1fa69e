// Teeth: wrapped diffuse (c + w) / (1 + w) under the specular lobe.
#include "shaders/teeth.h"
#include <algorithm>

namespace kao {

Vec3f TeethShader::scatter(const ShadingPoint& sp, const Vec3f& wi, const Vec3f& wo) const {
    const float c = sp.n.dot(wi);
    const float wrapped = std::max(0.0f, (c + look_.wrap) / (1.0f + look_.wrap));
    const float transmitted = 1.0f - look_.specular.fresnel(sp.n.dot(wo));  // as the skin
    return look_.enamel * (wrapped * transmitted / float(kPi)) + Vec3f(look_.specular.scatter(sp.n, wi, wo));
}

}  // namespace kao
