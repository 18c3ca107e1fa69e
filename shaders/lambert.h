// Lambert: the ideal diffuse shader, a constant albedo over the hemisphere. The foundation's
// material for every shot surface.
#pragma once
#include "render/shader.h"

namespace kao {

class LambertShader : public SurfaceShader {
public:
    explicit LambertShader(const Vec3f& albedo) : albedo_(albedo) {}
    Vec3f evaluate(const ShadingPoint&, const Vec3f&, const Vec3f&) const override;
    Vec3f albedo(const ShadingPoint&) const override { return albedo_; }

private:
    Vec3f albedo_;
};

}  // namespace kao
