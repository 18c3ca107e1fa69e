// Image drawing: every pixel whose centre is inside the disc takes its colour.
#include "inspection/image_drawing.h"
#include <algorithm>

namespace kao {

void draw_disc(Image& img, const Vec2d& c, double r, const Vec3f& col) {
    for (int y = int(c.y - r); y <= int(c.y + r); ++y)
        for (int x = int(c.x - r); x <= int(c.x + r); ++x) {
            if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
            if ((Vec2d(x + 0.5, y + 0.5) - c).length() > r) continue;
            float* p = &img.rgb[3 * (size_t(y) * size_t(img.width) + size_t(x))];
            p[0] = col.x;
            p[1] = col.y;
            p[2] = col.z;
        }
}

void draw_line(Image& img, const Vec2d& a, const Vec2d& b, double width, const Vec3f& col) {
    const int n = std::max(1, int((b - a).length()));
    for (int k = 0; k <= n; ++k) draw_disc(img, a + (b - a) * (double(k) / n), width / 2, col);
}

}  // namespace kao
