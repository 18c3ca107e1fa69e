// DistantEmitter: a distant light (the sun, a far key) as a cone of directions of angular
// diameter `angle`: hard-edged shadows at zero angle (a delta light), soft ones as it widens.
#pragma once
#include "render/emitter.h"

namespace kao {

class DistantEmitter : public Emitter {
public:
    // `toward`: direction toward the light; `irradiance`: on a surface facing it (RGB).
    DistantEmitter(const Vec3f& toward, const Vec3f& irradiance, float angle_rad, int samples);
    LightSample sample(const Vec3f& p, const Vec3f& n, const Vec2f& u) const override;

private:
    Vec3f axis_, t_, b_;    // the cone's axis and a frame around it
    Vec3f irradiance_;
    float cos_max_;         // cosine of the cone's half angle
};

}  // namespace kao
