// PatchAtlas: a texture laid out as one square tile per patch, in rows, each tile's inner square
// holding the patch's (u, w) from 0 to 1 (u to the right, w down) inside a gutter of repeated edge
// texels, so bilinear lookups and mip-maps near a tile's edge do not bleed in its neighbours. The
// face export bakes the photo projection into one [issue 7]: every patch of the face, whatever
// its shape, gets texels in proportion to the texture, and its (u, w) is its texture coordinate.
#pragma once
#include "base/math.h"
#include <cstdint>

namespace kao {

class PatchAtlas {
public:
    // Tiles for `patches` patches in a `size_px` square texture, `gutter_px` texels on every side;
    // std::invalid_argument if a tile would hold fewer than 2 texels inside its gutter.
    PatchAtlas(size_t patches, int size_px, int gutter_px = 2);

    // The smallest texture that gives `patches` tiles of `inner_px` texels inside the gutter.
    static int size_needed(size_t patches, int inner_px, int gutter_px = 2);

    int size_px() const { return size_; }
    int tile_px() const { return tile_; }
    // glTF texture coordinates (0 to 1, origin at the image's top-left) of (u, w) on `patch`.
    Vec2f uv(uint32_t patch, const Vec2f& uw) const;
    // The patch and (u, w) a texel shows (its centre; gutter texels show the nearest edge point);
    // false for texels outside every tile.
    bool texel_point(int x, int y, uint32_t& patch, Vec2f& uw) const;

private:
    size_t patches_;
    int size_, gutter_, per_row_, tile_;
};

}  // namespace kao
