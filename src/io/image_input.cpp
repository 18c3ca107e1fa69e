// Image input: OIIO reads RGB(A) as float; sRGB decoded to linear.
#include "io/image_input.h"
#include "base/error.h"
#include <OpenImageIO/imageio.h>
#include <cmath>

namespace kao {

namespace {
float srgb_to_linear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }
}  // namespace

Image load_image(const std::string& path, const std::string& color_space) {
    const bool srgb = color_space == "sRGB" || color_space == "srgb";
    if (!srgb && color_space != "linear" && color_space != "raw")
        throw InputError(path, "", "unknown colour space \"" + color_space + "\" (expected sRGB, linear or raw)");
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw InputError(path, "", "cannot read the image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<float> all(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data()))
        throw InputError(path, "", "cannot read the image's pixels: " + in->geterror());
    Image img;
    img.width = spec.width;
    img.height = spec.height;
    img.rgb.resize(size_t(img.width) * size_t(img.height) * 3);
    for (size_t i = 0; i < size_t(img.width) * size_t(img.height); ++i)
        for (int c = 0; c < 3; ++c) {
            const float v = all[i * size_t(spec.nchannels) + size_t(std::min(c, spec.nchannels - 1))];
            img.rgb[3 * i + size_t(c)] = srgb ? srgb_to_linear(v) : v;
        }
    return img;
}

}  // namespace kao
