// Glossy-diffuse sampling: pick a strategy with u.x, reuse the rescaled u.x for it.
#include "shaders/microfacet.h"
#include "render/sampling.h"

namespace kao {

float GlossyDiffuseSampling::sample(const Vec3f& n, const Vec3f& wo, const Vec2f& u, Vec3f& wi) const {
    if (u.x < specular_share) {
        Vec3f t, b;
        orthonormal_frame(n, t, b);
        if (!lobe.sample(n, t, b, wo, Vec2f(u.x / specular_share, u.y), wi)) return 0.0f;
    } else {
        wi = cosine_hemisphere(Vec2f((u.x - specular_share) / (1.0f - specular_share), u.y), n);
    }
    return pdf(n, wo, wi);
}

}  // namespace kao
