// Film: the finished pixels of one frame, the renderer's output and the EXR writer's input.
// Colour is scene-linear RGB with premultiplied alpha; depth is camera-space distance along the
// view axis (positive, +infinity where nothing was hit). Rows run top to bottom.
//
// The film covers the data window, which is the display window (the delivered format) grown by
// the overscan on every side: pixel (x, y) of the film is raster position (x + x0, y + y0) of the
// display window, so x0 and y0 are zero or negative. AOV buffers are empty unless the shot asks
// for them (AovSelection).
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace kao {

struct Film {
    int width = 0, height = 0;                  // the data window's size
    int x0 = 0, y0 = 0;                         // its upper-left corner in display raster pixels
    int display_width = 0, display_height = 0;  // the display window (the format)
    std::vector<float> rgba;   // 4 per pixel, premultiplied
    std::vector<float> depth;  // 1 per pixel

    // AOVs (see AovSelection): empty when not asked for.
    std::vector<float> normal;    // 3 per pixel: world shading normal at the pixel centre (0 on a miss)
    std::vector<float> position;  // 3 per pixel: world position at the pixel centre (0 on a miss)
    std::vector<float> motion;    // 2 per pixel: screen-space pixels per frame, +x right, +y up
    std::vector<float> albedo;    // 3 per pixel: filtered, premultiplied
    std::vector<float> part;      // 1 per pixel: FramePart at the pixel centre
    std::vector<float> shadow;    // 1 per pixel: shadow catchers' matte, filtered

    Film() = default;
    // A film without overscan.
    Film(int w, int h) : Film(w, h, 0, 0, w, h) {}
    Film(int w, int h, int x_origin, int y_origin, int display_w, int display_h)
        : width(w), height(h), x0(x_origin), y0(y_origin), display_width(display_w), display_height(display_h),
          rgba(size_t(w) * h * 4, 0.0f), depth(size_t(w) * h, std::numeric_limits<float>::infinity()) {}
    size_t index(int x, int y) const { return size_t(y) * width + x; }
    size_t pixels() const { return size_t(width) * size_t(height); }
};

}  // namespace kao
