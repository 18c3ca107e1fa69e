// SphereEmitter: a spherical area light of uniform radiance (a bulb, a round soft source),
// sampled uniformly over the cone of directions it subtends from the shading point, so every
// sample of an unoccluded sphere weighs the same: L times the cone's solid angle.
//
// Its surface emits outward only: from a point inside the sphere (or on it) there is no light
// (sample returns a zero weight). Shading points are on surfaces, which a light should not
// enclose; an outward-facing sphere sends nothing inward.
#pragma once
#include "render/emitter.h"

namespace kao {

class SphereEmitter : public Emitter {
public:
    SphereEmitter(const Vec3f& center, float radius, const Vec3f& radiance, int samples);
    LightSample sample(const Vec3f& p, const Vec3f& n, const Vec2f& u) const override;
    // The solid-angle density of `wi` from `p` (0 outside the cone or from inside the sphere).
    float pdf(const Vec3f& p, const Vec3f& n, const Vec3f& wi) const override;

private:
    Vec3f center_;
    float radius_;
    Vec3f radiance_;
};

}  // namespace kao
