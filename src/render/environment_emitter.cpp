// EnvironmentEmitter: the texel weights for importance sampling, the rotation about +Y, the
// wrapped bilinear lookup and the (s, t) to solid-angle change of density (dω = 2 pi^2 sin(theta)
// ds dt).
#include "render/environment_emitter.h"
#include "render/latlong.h"
#include <algorithm>
#include <cmath>

namespace kao {

namespace {

float brightness(const Vec3f& c) { return (std::abs(c.x) + std::abs(c.y) + std::abs(c.z)) / 3.0f; }

// Per texel: the brightest texel the bilinear lookup blends into its area (x wraps, y clamps),
// times the solid angle factor sin(theta) at its row's centre.
std::vector<double> texel_weights(const Image& img) {
    const int w = img.width, h = img.height;
    std::vector<double> bright(size_t(w) * size_t(h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) bright[size_t(y) * size_t(w) + size_t(x)] = brightness(img.texel(x, y));
    std::vector<double> weights(bright.size());
    for (int y = 0; y < h; ++y) {
        const double sin_theta = std::sin(kPi * (y + 0.5) / h);
        for (int x = 0; x < w; ++x) {
            double m = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int yy = std::clamp(y + dy, 0, h - 1), xx = ((x + dx) % w + w) % w;
                    m = std::max(m, bright[size_t(yy) * size_t(w) + size_t(xx)]);
                }
            weights[size_t(y) * size_t(w) + size_t(x)] = m * sin_theta;
        }
    }
    return weights;
}

// The image times the intensity; an empty image is one black texel.
Image scaled(Image img, float k) {
    if (img.width <= 0 || img.height <= 0) img = Image{1, 1, {0.0f, 0.0f, 0.0f}};
    for (float& v : img.rgb) v *= k;
    return img;
}

}  // namespace

EnvironmentEmitter::EnvironmentEmitter(Image image, float intensity, float rotation_rad, bool visible, int n)
    : image_(scaled(std::move(image), intensity)),
      cos_r_(std::cos(rotation_rad)),
      sin_r_(std::sin(rotation_rad)),
      visible_(visible),
      distribution_(texel_weights(image_), image_.width, image_.height) {
    samples = n;
}

// World = R_y(rotation) * image frame; R_y turns +X toward -Z for a positive angle.
Vec2f EnvironmentEmitter::coordinates(const Vec3f& d) const {
    const Vec3f local(cos_r_ * d.x - sin_r_ * d.z, d.y, sin_r_ * d.x + cos_r_ * d.z);
    return latlong_coordinates(local);
}

Vec3f EnvironmentEmitter::direction(const Vec2f& st) const {
    const Vec3f l = latlong_direction(st);
    return Vec3f(cos_r_ * l.x + sin_r_ * l.z, l.y, -sin_r_ * l.x + cos_r_ * l.z);
}

Vec3f EnvironmentEmitter::lookup(const Vec2f& st) const {
    const int w = image_.width;
    const float fx = st.x * float(w) - 0.5f, fy = st.y * float(image_.height) - 0.5f;
    const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
    const float tx = fx - float(x0), ty = fy - float(y0);
    const int xa = (x0 % w + w) % w, xb = (xa + 1) % w;
    return (image_.texel(xa, y0) * (1 - tx) + image_.texel(xb, y0) * tx) * (1 - ty) +
           (image_.texel(xa, y0 + 1) * (1 - tx) + image_.texel(xb, y0 + 1) * tx) * ty;
}

Vec3f EnvironmentEmitter::escaped(const Vec3f& d) const { return lookup(coordinates(d.normalized())); }

LightSample EnvironmentEmitter::sample(const Vec3f&, const Vec3f&, const Vec2f& u) const {
    LightSample s;
    s.distance = INFINITY;
    const Distribution2D::Sample st = distribution_.sample(u);
    const float sin_theta = std::sin(float(kPi) * st.p.y);
    if (!(st.pdf > 0.0f) || !(sin_theta > 0.0f)) return s;
    s.wi = direction(st.p);
    s.pdf = st.pdf / (2.0f * float(kPi * kPi) * sin_theta);
    s.weight = lookup(st.p) / s.pdf;
    return s;
}

float EnvironmentEmitter::pdf(const Vec3f&, const Vec3f&, const Vec3f& wi) const {
    const Vec2f st = coordinates(wi);
    const float sin_theta = std::sin(float(kPi) * st.y);
    if (!(sin_theta > 0.0f)) return 0.0f;
    return distribution_.pdf(st) / (2.0f * float(kPi * kPi) * sin_theta);
}

}  // namespace kao
