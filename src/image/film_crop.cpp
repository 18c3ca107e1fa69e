// Cropping a film to its display window, buffer by buffer (each with its own values per pixel).
#include "image/film_crop.h"
#include "base/error.h"
#include <algorithm>
#include <string>

namespace kao {

namespace {

// Copies the display window's rows of one interleaved buffer (`per_pixel` values a pixel).
std::vector<float> crop_buffer(const std::vector<float>& values, const Film& film, size_t per_pixel) {
    std::vector<float> out(size_t(film.display_width) * size_t(film.display_height) * per_pixel);
    const size_t row = size_t(film.display_width) * per_pixel;
    for (int y = 0; y < film.display_height; ++y) {
        const size_t from = film.index(-film.x0, y - film.y0) * per_pixel;
        std::copy_n(values.begin() + std::ptrdiff_t(from), row, out.begin() + std::ptrdiff_t(size_t(y) * row));
    }
    return out;
}

}  // namespace

Film crop_to_display(const Film& film) {
    if (film.x0 > 0 || film.y0 > 0 || film.display_width <= 0 || film.display_height <= 0 ||
        film.x0 + film.width < film.display_width || film.y0 + film.height < film.display_height)
        throw RenderError("the film's data window (" + std::to_string(film.width) + "x" + std::to_string(film.height) +
                          " at " + std::to_string(film.x0) + "," + std::to_string(film.y0) +
                          ") does not cover its display window (" + std::to_string(film.display_width) + "x" +
                          std::to_string(film.display_height) + ")");
    if (film.x0 == 0 && film.y0 == 0 && film.width == film.display_width && film.height == film.display_height)
        return film;
    Film out;
    out.width = out.display_width = film.display_width;
    out.height = out.display_height = film.display_height;
    const size_t pixels = film.pixels();
    for (std::vector<float> Film::*buffer : {&Film::rgba, &Film::depth, &Film::normal, &Film::position, &Film::motion,
                                             &Film::albedo, &Film::part, &Film::shadow}) {
        const std::vector<float>& values = film.*buffer;
        if (!values.empty()) out.*buffer = crop_buffer(values, film, values.size() / pixels);
    }
    return out;
}

}  // namespace kao
