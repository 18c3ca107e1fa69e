// Microfacet pieces shared by the glossy shaders: the GGX (Trowbridge-Reitz) distribution, the
// separable Smith masking term and Schlick's Fresnel, for a dielectric's rough specular lobe.
#pragma once
#include "base/math.h"
#include "render/shader.h"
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

    float alpha() const { return std::max(roughness * roughness, 1e-3f); }

    // A direction from the distribution of normals, D(h) cos(h), mirrored about h (wo toward the
    // viewer, n the normal, t and b a frame around it); none (false) below the surface.
    bool sample(const Vec3f& n, const Vec3f& t, const Vec3f& b, const Vec3f& wo, const Vec2f& u, Vec3f& wi) const {
        const float a2 = alpha() * alpha();
        const float cos2 = (1.0f - u.x) / (1.0f + (a2 - 1.0f) * u.x);
        const float c = std::sqrt(std::max(0.0f, cos2)), sn = std::sqrt(std::max(0.0f, 1.0f - cos2));
        const float phi = 2.0f * float(kPi) * u.y;
        const Vec3f h = t * (sn * std::cos(phi)) + b * (sn * std::sin(phi)) + n * c;
        wi = h * (2.0f * wo.dot(h)) - wo;
        return wi.dot(n) > 0.0f;
    }

    // The solid-angle density of `sample`'s directions: D(h) cos(h) / (4 |wo . h|).
    float pdf(const Vec3f& n, const Vec3f& wi, const Vec3f& wo) const {
        Vec3f h = wi + wo;
        const float hl = h.length();
        if (hl <= 0.0f || wi.dot(n) <= 0.0f) return 0.0f;
        h /= hl;
        const float a2 = alpha() * alpha(), ch = std::max(n.dot(h), 0.0f);
        const float d = (ch * ch) * (a2 - 1.0f) + 1.0f;
        return a2 / (float(kPi) * d * d) * ch / (4.0f * std::max(std::abs(wo.dot(h)), 1e-6f));
    }
};

// Sampling of a diffuse base under a specular lobe: the lobe with probability `specular_share`,
// else the cosine about n; the pdf is the mixture's.
struct GlossyDiffuseSampling {
    SpecularLobe lobe;
    float specular_share = 0.5f;

    float sample(const Vec3f& n, const Vec3f& wo, const Vec2f& u, Vec3f& wi) const;
    float pdf(const Vec3f& n, const Vec3f& wo, const Vec3f& wi) const {
        const float c = std::max(0.0f, wi.dot(n));
        return (1.0f - specular_share) * c / float(kPi) + specular_share * lobe.pdf(n, wi, wo);
    }
};

// The base of shaders with a diffuse part under a specular lobe: samples both for the integrator.
class GlossyShader : public SurfaceShader {
public:
    explicit GlossyShader(const GlossyDiffuseSampling& sampling) : sampling_(sampling) {}
    float sample_direction(const ShadingPoint& sp, const Vec3f& wo, const Vec2f& u, Vec3f& wi) const override {
        return sampling_.sample(sp.n, wo, u, wi);
    }
    float direction_pdf(const ShadingPoint& sp, const Vec3f& wo, const Vec3f& wi) const override {
        return sampling_.pdf(sp.n, wo, wi);
    }

private:
    GlossyDiffuseSampling sampling_;
};

}  // namespace kao
