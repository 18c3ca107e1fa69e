// EnvironmentEmitter: light from a lat-long (equirectangular) HDR image around the scene — an
// HDRI shot on set, a studio — importance-sampled by its texels' brightness.
//
// Mapping (render/latlong.h, Blender's Environment Texture in kao's +Y-up world): row 0 is
// straight up (+Y); left to right the image wraps -X, -Z, +X, +Z. The image centre faces +X and
// its left quarter (s = 1/4) faces -Z: what a camera in front of a face (at +Z, looking along
// -Z) sees straight ahead. `rotation` turns the whole environment about +Y, right-handed
// (counter-clockwise seen from above): at 90° the image centre faces -Z. In Blender the same turn
// is a Mapping node of type Texture with Z rotation = rotation (or type Point with -rotation)
// before the Environment Texture; Blender's +Z is kao's +Y, so the angle carries over.
//
// Sampling: a piecewise-constant 2D distribution over (s, t) with one cell per texel, weighted by
// the brightest texel of its 3x3 neighbourhood (the bilinear lookup can reach that far, so no
// direction with light has zero density) times sin(theta) of the row (the solid angle of its
// texels). The density in solid angle of a sampled direction is exactly
// pdf(s, t) / (2 pi^2 sin(theta)) at that direction's theta.
#pragma once
#include "render/emitter.h"
#include "image/image.h"
#include "render/piecewise_distribution.h"

namespace kao {

class EnvironmentEmitter : public Emitter {
public:
    // `image`: scene-linear RGB in the working space; `rotation_rad` about +Y.
    EnvironmentEmitter(Image image, float intensity, float rotation_rad, bool visible, int samples);
    LightSample sample(const Vec3f& p, const Vec3f& n, const Vec2f& u) const override;
    Vec3f escaped(const Vec3f& d) const override;
    bool visible_in_background() const override { return visible_; }
    // Escaping rays see it: the integrator also samples shaders toward it (MIS), with this
    // solid-angle density of `sample`'s directions (the same at every p and n).
    bool seen_by_escaping_rays() const override { return true; }
    float pdf(const Vec3f& p, const Vec3f& n, const Vec3f& wi) const override;
    // The image's (s, t) of a world direction, and the world direction at (s, t).
    Vec2f coordinates(const Vec3f& d) const;
    Vec3f direction(const Vec2f& st) const;

private:
    // Bilinear in the image (pixel centres at +0.5), wrapping around in s, clamped in t.
    Vec3f lookup(const Vec2f& st) const;

    Image image_;  // already multiplied by the intensity
    float cos_r_, sin_r_;
    bool visible_;
    Distribution2D distribution_;
};

}  // namespace kao
