// Distance heat: two rays per shading point into the reference, a five-stop diverging scale.
#include "shaders/distance_heat.h"
#include "render/surface_distance.h"
#include <algorithm>
#include <cmath>

namespace kao {

Vec3f heat_colour(float fraction, bool found) {
    if (!found) return Vec3f(1.0f, 0.0f, 1.0f);
    // Stops at -1, -0.5, 0, 0.5, 1 of the full scale (scene-linear RGB).
    static const Vec3f kStops[5] = {Vec3f(0.0f, 0.02f, 0.6f), Vec3f(0.05f, 0.45f, 1.0f), Vec3f(0.9f, 0.9f, 0.9f),
                                    Vec3f(1.0f, 0.45f, 0.02f), Vec3f(0.6f, 0.0f, 0.0f)};
    const float x = (std::clamp(fraction / kHeatFullScale, -1.0f, 1.0f) + 1.0f) * 2.0f;  // 0..4
    const int k = std::min(3, int(x));
    const float t = x - float(k);
    return kStops[k] * (1.0f - t) + kStops[k + 1] * t;
}

Vec3f DistanceHeatShader::emission(const ShadingPoint& sp, const Vec3f& wo) const {
    float signed_distance = 0;
    const PointDistance d = distance_along_normal(reference_, sp.p, sp.n, kHeatSearch * face_width_, &signed_distance);
    const float shade = 0.65f + 0.35f * std::max(0.0f, sp.n.dot(wo));
    return heat_colour(signed_distance / face_width_, d.distance >= 0) * shade;
}

}  // namespace kao
