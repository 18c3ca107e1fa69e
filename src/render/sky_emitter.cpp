// SkyEmitter: cosine-weighted directions about the geometric normal; weight = L / pdf = L pi / cos.
#include "render/sky_emitter.h"
#include "render/sampling.h"

namespace kao {

SkyEmitter::SkyEmitter(const Vec3f& radiance, bool visible, int n) : radiance_(radiance), visible_(visible) {
    samples = n;
}

LightSample SkyEmitter::sample(const Vec3f&, const Vec3f& ng, const Vec2f& u) const {
    LightSample s;
    s.wi = cosine_hemisphere(u, ng);
    s.distance = INFINITY;
    const float c = s.wi.dot(ng);
    if (c <= 1e-6f) return s;  // weight zero: the grazing edge of the hemisphere
    s.pdf = c / float(kPi);
    s.weight = radiance_ / s.pdf;
    return s;
}

}  // namespace kao
