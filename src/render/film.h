// Film: the finished pixels of one frame, the renderer's output and the EXR writer's input.
// Colour is scene-linear RGB with premultiplied alpha; depth is camera-space distance along the
// view axis (positive, +infinity where nothing was hit). Rows run top to bottom.
#pragma once
#include <cstddef>
#include <limits>
#include <vector>

namespace kao {

struct Film {
    int width = 0, height = 0;
    std::vector<float> rgba;   // 4 per pixel, premultiplied
    std::vector<float> depth;  // 1 per pixel

    Film() = default;
    Film(int w, int h)
        : width(w), height(h), rgba(size_t(w) * h * 4, 0.0f),
          depth(size_t(w) * h, std::numeric_limits<float>::infinity()) {}
    size_t index(int x, int y) const { return size_t(y) * width + x; }
};

}  // namespace kao
