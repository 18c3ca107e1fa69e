// RectEmitter: point q = corner + u.x edge_u + u.y edge_v, uniform in area; the solid-angle
// conversion uses the light's cosine at q, so the weight is zero behind the rectangle.
#include "render/rect_emitter.h"
#include <cmath>

namespace kao {

RectEmitter::RectEmitter(const Vec3f& center, const Vec3f& edge_u, const Vec3f& edge_v, const Vec3f& radiance, int n)
    : corner_(center - edge_u * 0.5f - edge_v * 0.5f), edge_u_(edge_u), edge_v_(edge_v), radiance_(radiance) {
    const Vec3f cross = edge_u.cross(edge_v);
    area_ = cross.length();
    normal_ = area_ > 0.0f ? cross / area_ : Vec3f(0.0f);
    samples = n;
}

LightSample RectEmitter::sample(const Vec3f& p, const Vec3f&, const Vec2f& u) const {
    LightSample s;
    const Vec3f q = corner_ + edge_u_ * u.x + edge_v_ * u.y;
    const Vec3f to = q - p;
    const float dist2 = to.length2();
    if (!(dist2 > 0.0f) || !(area_ > 0.0f)) return s;
    s.distance = std::sqrt(dist2);
    s.wi = to / s.distance;
    const float cos_light = -s.wi.dot(normal_);
    if (cos_light <= 0.0f) return s;  // behind the light, or in its plane
    s.pdf = dist2 / (cos_light * area_);
    s.weight = radiance_ * (cos_light * area_ / dist2);
    return s;
}

float RectEmitter::pdf(const Vec3f& p, const Vec3f&, const Vec3f& wi) const {
    const float cos_light = -wi.dot(normal_);
    if (cos_light <= 0.0f || !(area_ > 0.0f)) return 0.0f;
    const float t = (corner_ - p).dot(normal_) / wi.dot(normal_);  // along wi to the plane
    if (!(t > 0.0f)) return 0.0f;
    // The hit's (a, b) in corner + a edge_u + b edge_v, from the dual basis of the edges.
    const Vec3f h = p + wi * t - corner_;
    const Vec3f cross = edge_u_.cross(edge_v_);
    const float a = edge_v_.cross(cross).dot(h) / cross.length2(), b = cross.cross(edge_u_).dot(h) / cross.length2();
    if (a < 0.0f || a > 1.0f || b < 0.0f || b > 1.0f) return 0.0f;
    return t * t / (cos_light * area_);
}

}  // namespace kao
