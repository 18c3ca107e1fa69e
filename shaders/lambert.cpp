// Lambert: f = albedo / pi.
#include "shaders/lambert.h"

namespace kao {

Vec3f LambertShader::evaluate(const ShadingPoint&, const Vec3f&, const Vec3f&) const {
    return albedo_ * float(1.0 / kPi);
}

}  // namespace kao
