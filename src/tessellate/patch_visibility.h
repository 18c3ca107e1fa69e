// Patch visibility: which patches the camera cannot see, from a coarse depth buffer. Every patch
// is diced into an 8 x 8 grid, projected and rasterised into 2 x 2 pixel cells over the frame
// grown by edge_factor's 5% margin. A patch is hidden when none of its fragments can lie in front
// of what the buffer holds there or next to it, allowing for how far each coarse grid may stray
// from its patch (tessellate/flatness.h) and for a cell's width around every occluder's outline.
// A gap between occluders narrower than a cell (lids or lips all but closed) may not show: what
// lies behind it is diced coarser, still within offscreen_scale times the flatness tolerance. It needs no normals, so it holds whichever way a surface is oriented: the
// far side of a closed surface, what is behind the lips or the head, and what is outside the
// frame all come out hidden. Eyeballs and props are not in the buffer: what only they cover
// stays seen. Patches that reach behind the camera's near plane are seen.
#pragma once
#include "surface/patch_network.h"
#include "tessellate/dicing_camera.h"
#include <cstdint>
#include <vector>

namespace kao {

// 1 per patch: 1 when the camera cannot see any of it.
std::vector<uint8_t> hidden_patches(const PatchNetwork& network, const DicingCamera& camera);

}  // namespace kao
