// The emitter interface: what the integrator asks of a light at a shading point. Implementations
// live beside it, one per file (distant_emitter, sky_emitter, sphere_emitter, rect_emitter,
// environment_emitter); the shot's light descriptions (scene/lights.h) become emitters in
// batch/light_binding.
#pragma once
#include "base/math.h"

namespace kao {

// One sampled direction toward a light.
struct LightSample {
    Vec3f wi{0, 0, 1};        // unit direction from the shading point toward the light
    float distance = 0;       // to the sampled point on the light (infinity for distant and environment)
    Vec3f weight{0, 0, 0};    // incident radiance along -wi divided by the pdf (solid angle): the
                              // estimate is f(wi, wo) * cos * weight, when unshadowed; zero: no light
    float pdf = 0;            // solid-angle density of wi (0 for a delta light)
    bool delta = false;       // a single direction (a distant light of zero angle)
};

class Emitter {
public:
    virtual ~Emitter() = default;
    // A direction toward the light from `p` for the 2D sample `u` in [0, 1)^2. `n` is the
    // shading normal, turned toward the viewer: lights that sample a hemisphere (the uniform sky)
    // sample it about n, so the cosine the shader applies cancels their pdf; the integrator
    // culls directions below the geometric tangent plane itself.
    virtual LightSample sample(const Vec3f& p, const Vec3f& n, const Vec2f& u) const = 0;
    // Radiance seen along a ray that escapes the scene in direction `d` (environment and sky;
    // zero for lights with a position).
    virtual Vec3f escaped(const Vec3f& d) const { return Vec3f(0.0f); }
    // Lights that escaping rays see (sky, environment) are also found by sampling the shader;
    // the integrator weighs the two strategies by the power heuristic, with this density of
    // `sample`'s directions (solid angle).
    virtual bool seen_by_escaping_rays() const { return false; }
    virtual float pdf(const Vec3f& p, const Vec3f& n, const Vec3f& wi) const { return 0.0f; }
    // Whether escaped rays show it as the background (else alpha 0 there).
    virtual bool visible_in_background() const { return false; }
    // Shadow rays per camera sample.
    int samples = 1;
};

}  // namespace kao
