// Prop: Lambert scaled by the light the specular lobe lets through, plus the lobe; the texture
// lookup with glTF's wrap modes.
#include "shaders/prop.h"
#include <algorithm>
#include <cmath>

namespace kao {

namespace {

// Texel index `i` of a row or column of `n` texels, wrapped.
int wrap_index(int i, int n, TextureWrap wrap) {
    switch (wrap) {
    case TextureWrap::ClampToEdge: return std::clamp(i, 0, n - 1);
    case TextureWrap::MirroredRepeat: {
        const int period = 2 * n, k = ((i % period) + period) % period;
        return k < n ? k : period - 1 - k;
    }
    case TextureWrap::Repeat: break;
    }
    return ((i % n) + n) % n;
}

Vec3f texel(const PropTexture& t, int x, int y) {
    const float* p = &t.rgb[3 * (size_t(wrap_index(y, t.height, t.wrap_v)) * size_t(t.width) +
                                 size_t(wrap_index(x, t.width, t.wrap_u)))];
    return Vec3f(p[0], p[1], p[2]);
}

// A coordinate in texel units brought near the texture without changing what its wrap makes of
// it, so that the texel index fits an int: clamped just outside the edges, or moved by whole
// periods (n texels repeating, 2n mirrored: 2n serves both).
double near_texture(double p, int n, TextureWrap wrap) {
    if (wrap == TextureWrap::ClampToEdge) return std::clamp(p, -1.0, n + 1.0);
    return std::fmod(p, 2.0 * n);
}

}  // namespace

Vec3f texture_color(const PropTexture& t, const Vec2f& uv) {
    if (t.width <= 0 || t.height <= 0) return Vec3f(1.0f);
    // Texel (x, y) covers [x, x + 1) in texel units, its centre at +0.5.
    const double px = double(uv.x) * t.width, py = double(uv.y) * t.height;
    if (!std::isfinite(px) || !std::isfinite(py)) return Vec3f(0.0f);
    const double nx = near_texture(px, t.width, t.wrap_u), ny = near_texture(py, t.height, t.wrap_v);
    if (t.nearest) return texel(t, int(std::floor(nx)), int(std::floor(ny)));
    const double fx = nx - 0.5, fy = ny - 0.5;
    const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
    const float tx = float(fx - x0), ty = float(fy - y0);
    return (texel(t, x0, y0) * (1 - tx) + texel(t, x0 + 1, y0) * tx) * (1 - ty) +
           (texel(t, x0, y0 + 1) * (1 - tx) + texel(t, x0 + 1, y0 + 1) * tx) * ty;
}

Vec3f PropShader::scatter(const ShadingPoint& sp, const Vec3f& wi, const Vec3f& wo) const {
    const float c = sp.n.dot(wi);
    if (c <= 0.0f) return Vec3f(0.0f);
    const Vec3f albedo = base_color_at(sp);
    if (specular_.f0 <= 0.0f) return albedo * (c / float(kPi));
    const float transmitted = 1.0f - specular_.fresnel(c);
    return albedo * (c * transmitted / float(kPi)) + Vec3f(specular_.scatter(sp.n, wi, wo));
}

}  // namespace kao
