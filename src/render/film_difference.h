// How far one film's beauty is from another's: the relative RMSE of the display window's RGB
// (tools/bench --preview: a fast preview frame against the same frame at 16 samples).
#pragma once
#include "image/film.h"

namespace kao {

// sqrt(sum (a - ref)^2 / sum ref^2) over the display window's R, G and B (premultiplied, as the
// films hold them): 0 for equal films, 1 for a black one. The films must have the same windows;
// a RenderError otherwise. 0 when the reference is black and so is `a`.
double relative_rmse(const Film& a, const Film& reference);

}  // namespace kao
