// SkyEmitter: a uniform sky, constant radiance from every direction, sampled mostly by the cosine about
// the shading normal (the sky term of an ambient-occlusion look).
#pragma once
#include "render/emitter.h"

namespace kao {

class SkyEmitter : public Emitter {
public:
    SkyEmitter(const Vec3f& radiance, bool visible, int samples);
    LightSample sample(const Vec3f& p, const Vec3f& n, const Vec2f& u) const override;
    Vec3f escaped(const Vec3f&) const override { return radiance_; }
    bool seen_by_escaping_rays() const override { return true; }
    float pdf(const Vec3f& p, const Vec3f& n, const Vec3f& wi) const override;
    bool visible_in_background() const override { return visible_; }

private:
    Vec3f radiance_;
    bool visible_;
};

}  // namespace kao
