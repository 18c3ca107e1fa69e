// PatchAtlas: tile arithmetic.
#include "export/patch_atlas.h"
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kao {

PatchAtlas::PatchAtlas(size_t patches, int size_px, int gutter_px)
    : patches_(std::max<size_t>(1, patches)), size_(size_px), gutter_(gutter_px) {
    per_row_ = int(std::ceil(std::sqrt(double(patches_))));
    tile_ = size_ / per_row_;
    if (tile_ - 2 * gutter_ < 2)
        throw std::invalid_argument("a " + std::to_string(size_px) + " px atlas is too small for " +
                                    std::to_string(patches) + " patches");
}

int PatchAtlas::size_needed(size_t patches, int inner_px, int gutter_px) {
    return int(std::ceil(std::sqrt(double(std::max<size_t>(1, patches))))) * (inner_px + 2 * gutter_px);
}

Vec2f PatchAtlas::uv(uint32_t patch, const Vec2f& uw) const {
    const int col = int(patch) % per_row_, row = int(patch) / per_row_;
    const double inner = tile_ - 2 * gutter_;
    const double x = col * tile_ + gutter_ + double(uw.x) * inner;
    const double y = row * tile_ + gutter_ + double(uw.y) * inner;
    return Vec2f(float(x / size_), float(y / size_));
}

bool PatchAtlas::texel_point(int x, int y, uint32_t& patch, Vec2f& uw) const {
    const int col = x / tile_, row = y / tile_;
    if (col >= per_row_) return false;
    const size_t p = size_t(row) * size_t(per_row_) + size_t(col);
    if (p >= patches_) return false;
    patch = uint32_t(p);
    const double inner = tile_ - 2 * gutter_;
    const double u = (x - col * tile_ - gutter_ + 0.5) / inner, w = (y - row * tile_ - gutter_ + 0.5) / inner;
    uw = Vec2f(float(std::clamp(u, 0.0, 1.0)), float(std::clamp(w, 0.0, 1.0)));
    return true;
}

}  // namespace kao
