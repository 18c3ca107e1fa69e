// The openings' regions of a fine grid [S3.4], made once per distinct grid and kept for the
// process: a built face's OpeningSides point at their region (OpeningSides::region), so the
// regions need an address that outlives every copy of the face. Keyed by what opening_regions
// reads of the grid (its knots); safe to call from several threads at once.
#pragma once
#include "face/openings.h"
#include <vector>

namespace kao {

// opening_regions(fine), the same object for every grid with fine's knots.
const std::vector<OpeningRegion>& grid_opening_regions(const SplineSurface& fine);

}  // namespace kao
