// The relative RMSE of two films' beauty over the display window (see film_difference.h).
#include "render/film_difference.h"
#include "base/error.h"
#include <cmath>

namespace kao {

double relative_rmse(const Film& a, const Film& reference) {
    if (a.width != reference.width || a.height != reference.height || a.x0 != reference.x0 || a.y0 != reference.y0)
        throw RenderError("relative_rmse: films of different windows");
    double error = 0, norm = 0;
    for (int y = -reference.y0; y < -reference.y0 + reference.display_height; ++y)
        for (int x = -reference.x0; x < -reference.x0 + reference.display_width; ++x) {
            const size_t i = 4 * reference.index(x, y);
            for (size_t c = 0; c < 3; ++c) {
                const double d = double(a.rgba[i + c]) - double(reference.rgba[i + c]);
                error += d * d;
                norm += double(reference.rgba[i + c]) * double(reference.rgba[i + c]);
            }
        }
    if (norm == 0) return error == 0 ? 0.0 : INFINITY;
    return std::sqrt(error / norm);
}

}  // namespace kao
