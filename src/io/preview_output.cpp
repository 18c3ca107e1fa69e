// Previews: the display window (overscan cropped) as premultiplied RGB (the frame over black)
// through OCIO, quantised, written by OIIO.
#include "io/preview_output.h"
#include "io/image_input.h"
#include "base/error.h"
#include "image/film_crop.h"
#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cmath>
#include <filesystem>

namespace kao {

void check_preview(const PreviewSettings& p, const ColorConfig& color, const std::string& where) {
    if (p.format.empty()) return;
    if (p.format != "png" && p.format != "jpg") throw InputError(where, "", "preview format \"" + p.format + "\": expected png or jpg");
    std::vector<float> probe = {0.18f, 0.18f, 0.18f};
    color.to_display(probe, p.display, p.view, where);
}

std::string preview_path(const std::string& frame_path, const PreviewSettings& p) {
    return std::filesystem::path(frame_path).replace_extension(p.format).string();
}

void write_preview(const std::string& path, const Film& frame, const PreviewSettings& p, const ColorConfig& color) {
    const Film film = crop_to_display(frame);
    const size_t n = size_t(film.width) * size_t(film.height);
    std::vector<float> rgb(3 * n);
    for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) rgb[3 * i + size_t(c)] = film.rgba[4 * i + size_t(c)];
    color.to_display(rgb, p.display, p.view, path);
    std::vector<unsigned char> px(rgb.size());
    for (size_t i = 0; i < rgb.size(); ++i)
        px[i] = static_cast<unsigned char>(std::lround(std::clamp(rgb[i], 0.0f, 1.0f) * 255.0f));
    // By format name, not by the path's extension: the path may be a temporary file's.
    auto out = OIIO::ImageOutput::create(p.format == "jpg" ? "jpeg" : "png");
    OIIO::ImageSpec spec(film.width, film.height, 3, OIIO::TypeDesc::UINT8);
    if (p.format == "jpg") spec.attribute("Compression", "jpeg:92");
    if (!out || !out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT8, px.data()) || !out->close())
        throw RenderError("cannot write the preview " + path + ": " + oiio_error_line(out ? out->geterror() : OIIO::geterror()));
}

}  // namespace kao
