// Drawing into an Image for the inspection pictures: filled discs and lines of them, in pixel
// coordinates (origin at the top-left corner), clipped to the image; no blending.
#pragma once
#include "image/image.h"

namespace kao {

void draw_disc(Image& img, const Vec2d& centre, double radius, const Vec3f& colour);
// A line `width` pixels wide, as discs at every pixel along it.
void draw_line(Image& img, const Vec2d& a, const Vec2d& b, double width, const Vec3f& colour);

}  // namespace kao
