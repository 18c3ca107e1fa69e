// RectEmitter: a one-sided rectangular area light (a soft box, a window), uniform radiance over
// its face. It is sampled by area (a uniform point on the rectangle) and the density converted to
// solid angle, pdf = dist^2 / (cos_light area), so a sample weighs L cos_light area / dist^2.
// It emits along n = edge_u x edge_v only: from behind (or in its plane) there is no light.
// The edges need not be perpendicular: any parallelogram works the same way.
#pragma once
#include "render/emitter.h"

namespace kao {

class RectEmitter : public Emitter {
public:
    // `edge_u`, `edge_v`: the full edge vectors through `center`.
    RectEmitter(const Vec3f& center, const Vec3f& edge_u, const Vec3f& edge_v, const Vec3f& radiance, int samples);
    LightSample sample(const Vec3f& p, const Vec3f& n, const Vec2f& u) const override;
    // The solid-angle density of `wi` from `p`: 0 unless the ray meets the rectangle's front.
    float pdf(const Vec3f& p, const Vec3f& n, const Vec3f& wi) const override;

    const Vec3f& normal() const { return normal_; }
    float area() const { return area_; }

private:
    Vec3f corner_, edge_u_, edge_v_, normal_;
    float area_;
    Vec3f radiance_;
};

}  // namespace kao
