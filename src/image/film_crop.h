// The display window of a film: what a preview or a picture to look at shows. The film covers the
// display window plus the overscan (image/film.h); cropping keeps the display window's pixels of
// every buffer, so display pixel (0, 0) is the film's pixel (-x0, -y0).
#pragma once
#include "image/film.h"

namespace kao {

// A film of display_width x display_height with x0 = y0 = 0 and every non-empty buffer cropped.
// Throws RenderError if the display window does not lie inside the film's data window.
Film crop_to_display(const Film& film);

}  // namespace kao
