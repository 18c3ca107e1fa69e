// Photo projection: front weight cos^2 of the normal's angle to the front axis (front half only),
// side weight the square of its sideways part.
#include "shaders/photo_projection.h"

namespace kao {

PhotoProjection::PhotoProjection(std::shared_ptr<const Image> front, std::shared_ptr<const Image> side,
                                 PhotoMapping mapping, const Mat4d& world_to_face, PhotoBlend blend)
    : front_(std::move(front)), side_(std::move(side)), mapping_(mapping), world_to_face_(world_to_face), blend_(blend) {}

Vec3f PhotoProjection::color(const ShadingPoint& sp) const {
    const Vec3d p = transform_point(world_to_face_, Vec3d(sp.pref));
    Vec3d n = transform_direction(world_to_face_, Vec3d(sp.nref));
    n = n.length() > 0 ? n.normalized() : Vec3d(0, 0, 1);
    double wf = n.z > 0 ? n.z * n.z : 0.0, ws = n.x * n.x + (n.z < 0 ? n.z * n.z : 0.0);
    if (blend_ == PhotoBlend::Front) wf = 1, ws = 0;
    if (blend_ == PhotoBlend::Side) wf = 0, ws = 1;
    const double sum = wf + ws;
    if (sum <= 0) return side_->bilinear(mapping_.side_pixel(p).x, mapping_.side_pixel(p).y);
    Vec3f c(0.0f);
    if (wf > 0) {
        const Vec2d f = mapping_.front_pixel(p);
        c += front_->bilinear(f.x, f.y) * float(wf / sum);
    }
    if (ws > 0) {
        const Vec2d s = mapping_.side_pixel(p);
        c += side_->bilinear(s.x, s.y) * float(ws / sum);
    }
    return c;
}

}  // namespace kao
