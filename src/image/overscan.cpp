// Overscan: the pixels a frame's data window adds on each side of its display window.
#include "image/overscan.h"
#include <cmath>

namespace kao {

int overscan_pixels(int side, double overscan_percent) { return int(std::lround(side * overscan_percent / 100.0)); }

}  // namespace kao
