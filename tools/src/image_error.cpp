// Image error: both images read through OpenImageIO as float RGB.
#include "image_error.h"
#include "base/error.h"
#include <OpenImageIO/imagebuf.h>
#include <vector>

namespace kao {

namespace {

// The file's R, G and B as floats, with its size.
std::vector<float> read_rgb(const std::string& path, int& width, int& height) {
    OIIO::ImageBuf buf(path);
    if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) throw InputError(path, "", "cannot read the image: " + buf.geterror());
    const OIIO::ImageSpec& spec = buf.spec();
    const int r = spec.channelindex("R"), g = spec.channelindex("G"), b = spec.channelindex("B");
    if (r < 0 || g < 0 || b < 0) throw InputError(path, "", "the image has no R, G and B channels");
    width = spec.width;
    height = spec.height;
    std::vector<float> all(size_t(width) * size_t(height) * size_t(spec.nchannels));
    buf.get_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, all.data());
    std::vector<float> rgb(size_t(width) * size_t(height) * 3);
    for (size_t p = 0; p < size_t(width) * size_t(height); ++p) {
        const float* px = &all[p * size_t(spec.nchannels)];
        rgb[3 * p] = px[r], rgb[3 * p + 1] = px[g], rgb[3 * p + 2] = px[b];
    }
    return rgb;
}

}  // namespace

ImageError image_error(const std::string& image, const std::string& reference) {
    int w = 0, h = 0, rw = 0, rh = 0;
    const std::vector<float> a = read_rgb(image, w, h), ref = read_rgb(reference, rw, rh);
    if (w != rw || h != rh)
        throw InputError(image, "", std::to_string(w) + "x" + std::to_string(h) + " pixels, its reference " + reference +
                                        " " + std::to_string(rw) + "x" + std::to_string(rh));
    ImageError e;
    e.values = a.size();
    for (size_t i = 0; i < a.size(); ++i) {
        const double d = double(a[i]) - double(ref[i]);
        e.squared_error += d * d;
        e.reference_square += double(ref[i]) * double(ref[i]);
    }
    return e;
}

}  // namespace kao
