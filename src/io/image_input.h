// Image input through OpenImageIO: a photo or texture read into a scene-linear Image (an sRGB
// file decoded with the sRGB curve; "linear"/"raw" taken as they are). Colour management through
// OpenColorIO replaces the curve with the shot's config (issue 5).
#pragma once
#include "render/image.h"
#include <string>

namespace kao {

// Throws InputError naming the file when it cannot be read or the colour space is unknown.
Image load_image(const std::string& path, const std::string& color_space);

}  // namespace kao
