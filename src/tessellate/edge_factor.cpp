// Edge factor from the curve's projected length, coarser off-screen and behind the camera, and
// lowered where the curve is flat on screen.
#include "tessellate/edge_factor.h"
#include "surface/biquartic_patch.h"
#include "tessellate/flatness.h"
#include <algorithm>
#include <cmath>

namespace kao {

int edge_factor(const std::array<Vec3d, 5>& curve, const DicingCamera& cam, const DicingRate& rate, bool hidden) {
    constexpr int kSamples = 16;
    double length_px = 0;
    bool on_screen = false;
    Vec3d prev_world = curve[0];
    Vec2d prev_raster;
    double prev_depth;
    bool prev_front = cam.project(prev_world, prev_raster, prev_depth);
    Imath::Box2d screen_box;
    if (prev_front) screen_box.extendBy(prev_raster);
    for (int k = 1; k <= kSamples; ++k) {
        const Vec3d p = evaluate_quartic(curve, double(k) / kSamples);
        Vec2d r;
        double d;
        const bool front = cam.project(p, r, d);
        if (front) screen_box.extendBy(r);
        if (front && prev_front) {
            length_px += (r - prev_raster).length();
        } else {
            // Behind the camera: measure the world length as if seen face-on at its distance. Such
            // a piece is unseen; whether the curve is seen is decided by its points in front.
            const double dist = std::max(cam.near, std::min(cam.distance(p), cam.distance(prev_world)));
            length_px += (p - prev_world).length() * cam.focal_px / dist;
        }
        prev_world = p;
        prev_raster = r;
        prev_front = front;
    }
    const double margin = 0.05 * std::max(cam.width, cam.height);
    if (!screen_box.isEmpty() && screen_box.max.x >= -margin && screen_box.min.x <= cam.width + margin &&
        screen_box.max.y >= -margin && screen_box.min.y <= cam.height + margin)
        on_screen = true;
    const double target = rate.pixels * (on_screen && !hidden ? 1.0 : rate.offscreen_scale);
    const double n = std::ceil(length_px / std::max(target, 1e-6));
    return int(std::clamp(n, 1.0, double(rate.max_segments)));
}

int flat_factor(const std::array<Vec3d, 5>& curve, double normal_turn, const DicingCamera& cam, const DicingRate& rate,
                double scale) {
    if (rate.flatness_px <= 0) return 0;
    const double px_per_unit = pixels_per_unit_bound(curve.data(), curve.size(), cam);
    if (px_per_unit <= 0) return 0;
    const int turn = int(std::ceil(normal_turn / (rate.max_normal_turn * scale) - 1e-9));
    return std::max(flat_segments(curve_bend(curve) * px_per_unit, rate.flatness_px * scale), turn);
}

int curve_segments(const std::array<Vec3d, 5>& curve, double normal_turn, const DicingCamera& cam,
                   const DicingRate& rate, bool hidden) {
    const int by_length = edge_factor(curve, cam, rate, hidden);
    const int flat = flat_factor(curve, normal_turn, cam, rate, hidden ? rate.offscreen_scale : 1.0);
    return flat > 0 ? std::clamp(flat, 1, by_length) : by_length;
}

}  // namespace kao
