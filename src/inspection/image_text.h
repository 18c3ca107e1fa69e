// Text written into an Image for the inspection pictures (the expression sheet's names), by
// OpenImageIO's render_text in DejaVu Sans (Debian's fonts-dejavu-core, installed by tools/setup),
// antialiased over what is there, in pixel coordinates (origin at the top-left corner).
#pragma once
#include "image/image.h"
#include <string>

namespace kao {

// The font the inspection pictures write in (a name OpenImageIO finds among the system's fonts).
constexpr const char* kInspectionFont = "DejaVuSans";

// Writes `text` centred on x = `centre_x` with its baseline at y = `baseline`, `size` pixels
// high, or smaller, down to a third of that, so that it fits in `max_width` pixels; a RenderError
// if OpenImageIO cannot find the font.
void draw_text(Image& img, const std::string& text, int centre_x, int baseline, int size, int max_width,
               const Vec3f& colour);

}  // namespace kao
