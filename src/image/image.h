// Image: a scene-linear RGB raster in memory (photos, textures) with a bilinear lookup in pixel
// coordinates (origin at the top-left corner, pixel centres at +0.5), clamped at the edges.
#pragma once
#include "base/math.h"
#include <algorithm>
#include <cmath>
#include <vector>

namespace kao {

struct Image {
    int width = 0, height = 0;
    std::vector<float> rgb;  // 3 per pixel, rows top to bottom

    Vec3f texel(int x, int y) const {
        x = std::clamp(x, 0, width - 1);
        y = std::clamp(y, 0, height - 1);
        const float* p = &rgb[3 * (size_t(y) * size_t(width) + size_t(x))];
        return Vec3f(p[0], p[1], p[2]);
    }
    Vec3f bilinear(double px, double py) const {
        const double fx = px - 0.5, fy = py - 0.5;
        const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
        const float tx = float(fx - x0), ty = float(fy - y0);
        return (texel(x0, y0) * (1 - tx) + texel(x0 + 1, y0) * tx) * (1 - ty) +
               (texel(x0, y0 + 1) * (1 - tx) + texel(x0 + 1, y0 + 1) * tx) * ty;
    }
};

}  // namespace kao
