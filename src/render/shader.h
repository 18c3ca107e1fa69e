// The shader interface: what the integrator asks of a surface's material at a hit point.
// Implementations live in shaders/, one model per file; the shot's loader picks them.
#pragma once
#include "base/math.h"
#include "render/sampling.h"
#include <cstdint>
#include <optional>

namespace kao {

// The shading context of one hit: world position, normals facing the viewer, patch coordinates.
struct ShadingPoint {
    Vec3f p;
    Vec3f ng;  // geometric normal
    Vec3f n;   // shading normal (evaluated on the patch, interpolated)
    Vec2f uw;  // (u, w) on the patch
    Vec3f pref, nref;  // the point and its normal on the reference patch (Pref; else p and n)
    Vec3f shadow_origin;  // where shadow rays start: p lifted onto the smooth surface (shadow_terminator.h)
    uint32_t patch = 0;
    uint32_t surface = 0;
    float time = 0;  // the ray's time over the shutter (0 open, 1 close): shadow rays trace at it
    // The shader's texture colour at this hit, looked up once (SurfaceShader::look_up) for all the
    // light samples that follow; empty: each call looks it up itself.
    std::optional<Vec3f> texture;
};

class SurfaceShader {
public:
    virtual ~SurfaceShader() = default;
    // Looks the shader's textures up at sp once per hit (ShadingPoint::texture), before scatter,
    // albedo and emission are asked there: a hit's light samples then share one lookup (the
    // photo projection's was read once per light sample). Shaders without a texture do nothing.
    virtual void look_up(ShadingPoint&) const {}
    // Radiance reflected toward wo per unit radiance arriving from wi: f(wi, wo) times the cosine
    // on the shading normal (wi toward the light, wo toward the viewer, both unit). Wrap-lit
    // shaders may reach a little past the terminator; the integrator has already culled wi below
    // the geometric tangent plane.
    virtual Vec3f scatter(const ShadingPoint& sp, const Vec3f& wi, const Vec3f& wo) const = 0;
    // Directional-hemispherical reflectance: the sky term's weight and the albedo AOV.
    virtual Vec3f albedo(const ShadingPoint& sp) const = 0;
    // Radiance the surface gives off toward wo by itself, unlit and unshadowed; zero for every
    // physical material. Diagnostic shaders (shaders/zebra) draw with it so lights do not mix in.
    virtual Vec3f emission(const ShadingPoint& sp, const Vec3f& wo) const { return Vec3f(0.0f); }
    // Importance sampling of the shader's own reflection, the integrator's second strategy for
    // lights that escaping rays see (sky, environment): a direction wi for the 2D sample u and
    // its solid-angle pdf (0: none). The default, the cosine about n, suits diffuse shaders;
    // glossy ones mix in their lobe (shaders/microfacet.h).
    virtual float sample_direction(const ShadingPoint& sp, const Vec3f& wo, const Vec2f& u, Vec3f& wi) const {
        wi = cosine_hemisphere(u, sp.n);
        return direction_pdf(sp, wo, wi);
    }
    virtual float direction_pdf(const ShadingPoint& sp, const Vec3f&, const Vec3f& wi) const {
        return std::max(0.0f, wi.dot(sp.n)) / float(kPi);
    }
    // A shadow catcher (shaders/shadow_catcher) is invisible in RGB; the integrator turns the
    // shadow it receives into alpha and the `shadow` AOV.
    virtual bool shadow_catcher() const { return false; }
};

}  // namespace kao
