// Zebra: the reflected view direction's angle from the axis, cut into light and dark bands.
#include "shaders/zebra.h"
#include <algorithm>
#include <cmath>

namespace kao {

Vec3f ZebraShader::emission(const ShadingPoint& sp, const Vec3f& wo) const {
    const Vec3f r = sp.n * (2.0f * sp.n.dot(wo)) - wo;  // mirror direction of the view ray
    const float angle = std::acos(std::clamp(r.normalized().dot(axis_), -1.0f, 1.0f));
    const float band = angle / float(kPi) * float(stripes_);
    const bool light = band - std::floor(band) < 0.5f;
    return light ? Vec3f(0.9f) : Vec3f(0.02f);
}

}  // namespace kao
