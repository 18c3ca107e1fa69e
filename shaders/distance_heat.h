// Distance heat: a diagnostic shader for `kao build --inspect` with `--reference-mesh`. It colours
// the built surface by its signed distance to the reference mesh, measured along the surface's
// normal both ways (the nearer hit; the reference figures' measure seen from the surface), as a
// fraction of the face width: white on the reference, toward red where the surface lies outside
// it (too big there), toward blue where it lies inside (too small); magenta where no reference
// surface is within kHeatSearch. Unlit (emission), with a little view-facing shade for shape.
#pragma once
#include "render/ray_scene.h"
#include "render/shader.h"

namespace kao {

// The colour scale: saturated at +-kHeatFullScale of the face width.
constexpr float kHeatFullScale = 0.06f;
constexpr float kHeatSearch = 0.25f;  // of the face width, as the report's reference figures
// The scale's colour for a signed distance (fraction of the face width); `found` false: magenta.
Vec3f heat_colour(float fraction, bool found = true);

class DistanceHeatShader : public SurfaceShader {
public:
    // `reference` must outlive the shader.
    DistanceHeatShader(const RayScene& reference, float face_width) : reference_(reference), face_width_(face_width) {}
    Vec3f scatter(const ShadingPoint&, const Vec3f&, const Vec3f&) const override { return Vec3f(0.0f); }
    Vec3f albedo(const ShadingPoint&) const override { return Vec3f(0.0f); }
    Vec3f emission(const ShadingPoint& sp, const Vec3f& wo) const override;

private:
    const RayScene& reference_;
    float face_width_;
};

}  // namespace kao
