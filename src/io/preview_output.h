// Previews for dailies (kao render --preview png|jpg): each frame's beauty, as it would look over
// black, through a display and view of the colour config, written as an 8-bit PNG or JPEG beside
// the EXR. The EXR stays the master: scene-linear, untouched by the view.
#pragma once
#include "io/color_config.h"
#include "image/film.h"
#include <string>

namespace kao {

struct PreviewSettings {
    std::string format;  // "png" or "jpg"; empty: no preview
    std::string display = "sRGB";
    std::string view = "Standard";
};

// Throws InputError (naming `where`) for an unknown format, display or view.
void check_preview(const PreviewSettings& p, const ColorConfig& color, const std::string& where);
// The preview's path: the frame's path with the format's extension.
std::string preview_path(const std::string& frame_path, const PreviewSettings& p);
// The film's display window (the overscan cropped) over black, through the display and view.
void write_preview(const std::string& path, const Film& film, const PreviewSettings& p, const ColorConfig& color);

}  // namespace kao
