// Eye: a diffuse eyeball [S4.5]: white sclera, a coloured iris and a dark pupil, laid out by the
// angle from the eyeball's gaze axis (RaySphere coordinates: uw.x). The glossy cornea comes with
// the shading issue (issue 5).
#pragma once
#include "render/shader.h"

namespace kao {

struct EyeLook {
    Vec3f sclera{0.78f, 0.75f, 0.72f};
    Vec3f iris{0.20f, 0.12f, 0.06f};
    Vec3f pupil{0.01f, 0.01f, 0.01f};
    float iris_angle = 0.52f;   // radians from the axis: an iris 12 mm across on a 24 mm eye
    float pupil_angle = 0.18f;
};

class EyeShader : public SurfaceShader {
public:
    explicit EyeShader(const EyeLook& look = {}) : look_(look) {}
    Vec3f evaluate(const ShadingPoint& sp, const Vec3f&, const Vec3f&) const override;
    Vec3f albedo(const ShadingPoint& sp) const override;

private:
    EyeLook look_;
};

}  // namespace kao
