// Teeth: ivory enamel. A soft wrap stands in for the light that enamel and dentine let through,
// under a wet, fairly sharp specular lobe.
#pragma once
#include "render/shader.h"
#include "shaders/microfacet.h"

namespace kao {

struct TeethLook {
    Vec3f enamel{0.78f, 0.74f, 0.66f};
    float wrap = 0.2f;
    SpecularLobe specular{0.04f, 0.3f};
};

class TeethShader : public GlossyShader {
public:
    explicit TeethShader(const TeethLook& look = {}) : GlossyShader({look.specular, 0.3f}), look_(look) {}
    Vec3f scatter(const ShadingPoint& sp, const Vec3f& wi, const Vec3f& wo) const override;
    Vec3f albedo(const ShadingPoint&) const override { return look_.enamel; }

private:
    TeethLook look_;
};

}  // namespace kao
