// Lambert: the ideal diffuse shader, a constant albedo over the hemisphere: the face's oral cavity
// (batch/shader_binding); shot surfaces and props wear shaders/prop (Lambert under a specular lobe).
#pragma once
#include "render/shader.h"

namespace kao {

class LambertShader : public SurfaceShader {
public:
    explicit LambertShader(const Vec3f& albedo) : albedo_(albedo) {}
    Vec3f scatter(const ShadingPoint& sp, const Vec3f& wi, const Vec3f& wo) const override;
    Vec3f albedo(const ShadingPoint&) const override { return albedo_; }

private:
    Vec3f albedo_;
};

}  // namespace kao
