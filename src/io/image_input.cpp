// Image input: OIIO reads RGB(A) as float; OpenColorIO converts it to the working space.
#include "io/image_input.h"
#include "base/error.h"
#include "io/color_config.h"
#include <OpenImageIO/imageio.h>
#include <algorithm>

namespace kao {

Image load_image(const std::string& path, const std::string& color_space, const ColorConfig& color) {
    if (!color.has_color_space(color_space)) {
        std::vector<float> none;
        color.to_working(none, color_space, path);  // throws, naming the spaces the config has
    }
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
            img.rgb[3 * i + size_t(c)] = v;
        }
    color.to_working(img.rgb, color_space, path);
    return img;
}

std::string image_open_error(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (in) return "";
    const std::string why = OIIO::geterror();
    return why.empty() ? "not an image OpenImageIO reads" : why;
}

}  // namespace kao
