// Zebra: reflection lines [S3.5, Fig. 12], the surface designer's test of smoothness. The surface
// mirrors an environment of stripes around a fixed axis: a stripe is a band of angle between the
// reflected view direction and the axis. Reflection lines follow the normal, so they break where
// the surface does (G0), kink where the tangent plane is only just continuous and the curvature
// jumps (G1), and bend smoothly across C2 borders. Unlit: the stripes are the shader's emission.
#pragma once
#include "render/shader.h"

namespace kao {

class ZebraShader : public SurfaceShader {
public:
    // `stripes`: light-dark pairs over the half turn from along the axis to against it.
    explicit ZebraShader(const Vec3f& axis = Vec3f(0, 1, 0), int stripes = 12) : axis_(axis.normalized()), stripes_(stripes) {}
    Vec3f scatter(const ShadingPoint&, const Vec3f&, const Vec3f&) const override { return Vec3f(0.0f); }
    Vec3f albedo(const ShadingPoint&) const override { return Vec3f(0.0f); }
    Vec3f emission(const ShadingPoint& sp, const Vec3f& wo) const override;

private:
    Vec3f axis_;
    int stripes_;
};

}  // namespace kao
