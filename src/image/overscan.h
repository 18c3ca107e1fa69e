// Overscan: the pixels a frame's data window adds on each side of its display window.
#pragma once

namespace kao {

// The pixels the overscan adds on each end of a display dimension of `side` pixels:
// `overscan_percent` of it, rounded to the nearest pixel.
int overscan_pixels(int side, double overscan_percent);

}  // namespace kao
