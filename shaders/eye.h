// Eye: the eyeball sphere [S4.5]: white sclera, a coloured iris and a dark pupil, laid out by the
// angle from the eyeball's gaze axis (RaySphere coordinates: uw.x), so the iris turns with the
// eyeball; under a glossy cornea that gives the eye its highlight. The skin around the openings
// hides the rest of the sphere, so the iris is seen only through them.
#pragma once
#include "render/shader.h"
#include "shaders/microfacet.h"

namespace kao {

struct EyeLook {
    Vec3f sclera{0.78f, 0.75f, 0.72f};
    Vec3f iris{0.20f, 0.12f, 0.06f};
    Vec3f pupil{0.01f, 0.01f, 0.01f};
    float iris_angle = 0.52f;   // radians from the axis: an iris 12 mm across on a 24 mm eye
    float pupil_angle = 0.18f;
    SpecularLobe cornea{0.025f, 0.12f};  // the tear film: IOR 1.376, nearly a mirror
};

class EyeShader : public GlossyShader {
public:
    explicit EyeShader(const EyeLook& look = {}) : GlossyShader({look.cornea, 0.5f}), look_(look) {}
    Vec3f scatter(const ShadingPoint& sp, const Vec3f& wi, const Vec3f& wo) const override;
    Vec3f albedo(const ShadingPoint& sp) const override;

private:
    EyeLook look_;
};

}  // namespace kao
