// PNG output through OpenImageIO; a film shows its display window (the overscan cropped).
#include "io/png_output.h"
#include "io/image_input.h"
#include "base/error.h"
#include "render/film_crop.h"
#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cmath>

namespace kao {

namespace {

unsigned char encode(float linear) {
    const float v = std::clamp(linear, 0.0f, 1.0f);
    const float s = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
    return static_cast<unsigned char>(std::lround(s * 255.0f));
}

void write_rgb8(const std::string& path, int w, int h, const std::vector<unsigned char>& px) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw RenderError(path + ": cannot write a PNG: " + OIIO::geterror());
    const OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::UINT8);
    if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT8, px.data()) || !out->close())
        throw RenderError(path + ": cannot write a PNG: " + out->geterror());
}

}  // namespace

void write_png(const std::string& path, const Film& frame, const Vec3f& bg) {
    const Film film = crop_to_display(frame);
    std::vector<unsigned char> px(size_t(film.width) * size_t(film.height) * 3);
    for (size_t i = 0; i < size_t(film.width) * size_t(film.height); ++i) {
        const float* p = &film.rgba[4 * i];
        for (int c = 0; c < 3; ++c) px[3 * i + size_t(c)] = encode(p[c] + (1 - p[3]) * bg[c]);
    }
    write_rgb8(path, film.width, film.height, px);
}

void write_png(const std::string& path, const Image& image) {
    std::vector<unsigned char> px(image.rgb.size());
    for (size_t i = 0; i < px.size(); ++i) px[i] = encode(image.rgb[i]);
    write_rgb8(path, image.width, image.height, px);
}

}  // namespace kao
