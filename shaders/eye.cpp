// Eye: sclera, iris and pupil by the angle from the gaze axis, with a soft limbus.
#include "shaders/eye.h"
#include <algorithm>

namespace kao {

Vec3f EyeShader::albedo(const ShadingPoint& sp) const {
    const float a = sp.uw.x;
    if (a < look_.pupil_angle) return look_.pupil;
    const float limbus = std::clamp((a - look_.iris_angle) / 0.04f + 0.5f, 0.0f, 1.0f);
    return look_.iris * (1 - limbus) + look_.sclera * limbus;
}

Vec3f EyeShader::evaluate(const ShadingPoint& sp, const Vec3f&, const Vec3f&) const {
    return albedo(sp) * float(1.0 / kPi);
}

}  // namespace kao
