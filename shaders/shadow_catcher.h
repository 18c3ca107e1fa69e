// Shadow catcher: a holdout surface standing in for the live plate's ground or wall. It is never
// seen in RGB; the integrator compares the light it receives with and without occlusion and
// writes the difference as alpha and the `shadow` AOV, so a composite over the plate darkens the
// plate just where the CG casts its shadow. It still blocks rays, like the real ground.
#pragma once
#include "render/shader.h"
#include <algorithm>

namespace kao {

class ShadowCatcherShader : public SurfaceShader {
public:
    // A white Lambert: the ratio of shadowed to unshadowed light does not depend on the colour.
    Vec3f scatter(const ShadingPoint& sp, const Vec3f& wi, const Vec3f&) const override {
        return Vec3f(std::max(0.0f, sp.n.dot(wi)) / float(kPi));
    }
    Vec3f albedo(const ShadingPoint&) const override { return Vec3f(0.0f); }
    bool shadow_catcher() const override { return true; }
};

}  // namespace kao
