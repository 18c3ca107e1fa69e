// Prop: the basic material of a shot's props (a floor, a table, a set piece): a diffuse albedo
// under a rough dielectric specular lobe; specular 0 is plain Lambert.
#pragma once
#include "render/shader.h"
#include "shaders/microfacet.h"

namespace kao {

class PropShader : public GlossyShader {
public:
    PropShader(const Vec3f& albedo, const SpecularLobe& specular)
        : GlossyShader({specular, specular.f0 > 0.0f ? 0.3f : 0.0f}), albedo_(albedo), specular_(specular) {}
    Vec3f scatter(const ShadingPoint& sp, const Vec3f& wi, const Vec3f& wo) const override;
    Vec3f albedo(const ShadingPoint&) const override { return albedo_; }

private:
    Vec3f albedo_;
    SpecularLobe specular_;
};

}  // namespace kao
