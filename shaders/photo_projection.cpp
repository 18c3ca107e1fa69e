// Photo projection: the front and side photos at the reference point, each read inside its
// silhouette, mixed by the patch's photo choice.
#include "shaders/photo_projection.h"
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace kao {

Vec2d ProjectedPhoto::inside(const Vec2d& px) const {
    const std::vector<double>& first = silhouette.first;
    if (first.empty()) return px;
    const size_t row = size_t(std::clamp(int(std::floor(px.y)), 0, int(first.size()) - 1));
    if (first[row] < 0) return px;
    // Pixel x's centre is x + 0.5.
    const double lo = first[row] + 0.5 + kInsideMarginPx, hi = silhouette.last[row] + 0.5 - kInsideMarginPx;
    return Vec2d(lo > hi ? 0.5 * (lo + hi) : std::clamp(px.x, lo, hi), px.y);
}

Vec3f ProjectedPhoto::color(const Vec2d& px, const Vec2d& along, double radius_px) const {
    if (radius_px < 0.5) return color(px);
    constexpr int kTaps = 7;
    Vec3f sum(0.0f);
    for (int k = 0; k < kTaps; ++k) sum += color(px + along * (radius_px * (2.0 * k / (kTaps - 1) - 1.0)));
    return sum / float(kTaps);
}

PhotoProjection::PhotoProjection(ProjectedPhoto front, ProjectedPhoto side, PhotoMapping mapping,
                                 const Mat4d& world_to_face, std::shared_ptr<const PhotoChoice> choice,
                                 uint32_t first_patch)
    : front_(std::move(front)), side_(std::move(side)), mapping_(mapping), world_to_face_(world_to_face),
      choice_(std::move(choice)), first_patch_(first_patch) {}

double PhotoProjection::front_weight(const ShadingPoint& sp) const {
    const size_t patch = sp.patch >= first_patch_ ? size_t(sp.patch - first_patch_) : SIZE_MAX;
    return choice_->front_weight(patch, sp.uw.x, sp.uw.y);
}

Vec3f PhotoProjection::photo_color(bool front, const Vec3d& p, const Vec3d& n) const {
    // The photo's axis and its image plane's (right, up) directions, world to pixels: the front
    // photo's x is +X, the side photo's x is +Z or -Z (side_sign); both photos' y run down.
    const double facing = std::abs(front ? n.z : n.x);
    const Vec2d normal_px = front ? Vec2d(n.x, -n.y) : Vec2d(mapping_.side_sign * n.z, -n.y);
    const double grazing = std::clamp(1.0 - facing / kGrazingCosine, 0.0, 1.0);
    const Vec2d along = normal_px.length() > 1e-9 ? Vec2d(-normal_px.y, normal_px.x).normalized() : Vec2d(0, 1);
    const ProjectedPhoto& photo = front ? front_ : side_;
    return photo.color(front ? mapping_.front_pixel(p) : mapping_.side_pixel(p), along, kGrazingBlurPx * grazing * grazing);
}

Vec3f PhotoProjection::color(const ShadingPoint& sp) const {
    const Vec3d p = transform_point(world_to_face_, Vec3d(sp.pref));
    Vec3d n = transform_direction(world_to_face_, Vec3d(sp.nref));
    n = n.length() > 0 ? n.normalized() : Vec3d(0, 0, 1);
    const double wf = front_weight(sp);
    Vec3f c(0.0f);
    if (wf > 0) c += photo_color(true, p, n) * float(wf);
    if (wf < 1) c += photo_color(false, p, n) * float(1 - wf);
    return c;
}

}  // namespace kao
