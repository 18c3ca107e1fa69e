// Microfacet pieces shared by the glossy shaders: the GGX (Trowbridge-Reitz) distribution, the
// separable Smith masking term and Schlick's Fresnel, for a dielectric's rough specular lobe.
#pragma once
#include "base/math.h"
#include <algorithm>
#include <cmath>

namespace kao {

// A rough dielectric reflection lobe: f(wi, wo) cos(wi) for GGX alpha = roughness^2 and normal
// incidence reflectance f0 (0.028 skin, 0.025 cornea, 0.04 most props).
struct SpecularLobe {
    float f0 = 0.04f;
    float roughness = 0.5f;

    // Schlick's Fresnel at the angle whose cosine is c.
    float fresnel(float c) const {
        const float m = 1.0f - std::clamp(c, 0.0f, 1.0f), m2 = m * m;
        return f0 + (1.0f - f0) * m2 * m2 * m;
    }

    float scatter(const Vec3f& n, const Vec3f& wi, const Vec3f& wo) const {
        const float ci = n.dot(wi), co = n.dot(wo);
        if (ci <= 0.0f || co <= 0.0f) return 0.0f;
        Vec3f h = wi + wo;
        const float hl = h.length();
        if (hl <= 0.0f) return 0.0f;
        h /= hl;
        const float a = std::max(roughness * roughness, 1e-3f), a2 = a * a;
        const float ch = std::max(n.dot(h), 0.0f);
        const float d = (ch * ch) * (a2 - 1.0f) + 1.0f;
        const float D = a2 / (float(kPi) * d * d);
        auto g1 = [a2](float c) { return 2.0f * c / (c + std::sqrt(a2 + (1.0f - a2) * c * c)); };
        const float G = g1(ci) * g1(co);
        return fresnel(wi.dot(h)) * D * G / (4.0f * co);  // times cos(wi) / (4 cos(wi) cos(wo))
    }
};

}  // namespace kao
