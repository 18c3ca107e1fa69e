// Lambert: f = albedo / pi.
#include "shaders/lambert.h"
#include <algorithm>

namespace kao {

Vec3f LambertShader::scatter(const ShadingPoint& sp, const Vec3f& wi, const Vec3f&) const {
    return albedo_ * float(std::max(0.0f, sp.n.dot(wi)) / kPi);
}

}  // namespace kao
