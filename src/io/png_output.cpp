// PNG output through OpenImageIO, to a file or into memory; a film shows its display window (the
// overscan cropped).
#include "io/png_output.h"
#include "io/image_input.h"
#include "base/error.h"
#include "image/film_crop.h"
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <cmath>
#include <vector>

namespace kao {

namespace {

// The sRGB curve's 8-bit code of a linear value.
unsigned char encode_exactly(float linear) {
    const float v = std::clamp(linear, 0.0f, 1.0f);
    const float s = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
    return static_cast<unsigned char>(std::lround(s * 255.0f));
}

// Where the code steps up: steps[b] is the least linear value whose code is b (b > 0), found once
// by bisection on the curve itself (over the floats in [0, 1], ordered as their bits are), so that
// a pixel's code is a look-up among them instead of a power, and the same code.
const std::array<float, 256>& code_steps() {
    static const std::array<float, 256> steps = [] {
        std::array<float, 256> s{};
        const auto bits = [](float f) { uint32_t u; std::memcpy(&u, &f, 4); return u; };
        const auto value = [](uint32_t u) { float f; std::memcpy(&f, &u, 4); return f; };
        s[0] = -INFINITY;
        for (int b = 1; b < 256; ++b) {
            uint32_t lo = bits(0.0f), hi = bits(1.0f);  // encode(lo) < b <= encode(hi)
            while (hi - lo > 1) {
                const uint32_t mid = lo + (hi - lo) / 2;
                (encode_exactly(value(mid)) >= b ? hi : lo) = mid;
            }
            s[size_t(b)] = value(hi);
        }
        return s;
    }();
    return steps;
}

// The code of the least float of each run of 2^16 floats in [0, 1) (by their bits), where a
// search for a value's code starts: within a run the code steps up at most once (16 KB, made once).
constexpr int kRunBits = 16;
const std::vector<unsigned char>& run_codes() {
    static const std::vector<unsigned char> codes = [] {
        const std::array<float, 256>& s = code_steps();
        std::vector<unsigned char> c(size_t(0x3f800000u >> kRunBits));
        for (size_t k = 0; k < c.size(); ++k) {
            const uint32_t bits = uint32_t(k) << kRunBits;
            float f;
            std::memcpy(&f, &bits, 4);
            c[k] = static_cast<unsigned char>(std::upper_bound(s.begin() + 1, s.end(), f) - s.begin() - 1);
        }
        return c;
    }();
    return codes;
}

// The greatest b with steps[b] <= linear (0 below the first step, NaN as encode_exactly says).
unsigned char encode(float linear) {
    if (std::isnan(linear)) return encode_exactly(linear);
    const std::array<float, 256>& s = code_steps();
    if (!(linear > 0.0f)) return 0;  // every step above 0 is positive
    if (linear >= 1.0f) return 255;  // steps[255] <= 1
    uint32_t bits;
    std::memcpy(&bits, &linear, 4);
    int b = run_codes()[bits >> kRunBits];
    while (b < 255 && s[size_t(b + 1)] <= linear) ++b;
    return static_cast<unsigned char>(b);
}

// The pixels as a PNG at `path`, or, with `memory`, into it (the path then only names the
// format); the error's text if it fails, else "".
std::string write_rgb8(const std::string& path, int w, int h, const std::vector<unsigned char>& px,
                       OIIO::Filesystem::IOProxy* memory, PngPacking packing) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) return OIIO::geterror();
    OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::UINT8);
    if (packing == PngPacking::Fast) {
        spec.attribute("compression", "zip:1");
        spec.attribute("png:filter", 8);  // PNG_FILTER_NONE
    }
    if ((memory && !out->set_ioproxy(memory)) || !out->open(path, spec) ||
        !out->write_image(OIIO::TypeDesc::UINT8, px.data()) || !out->close())
        return out->geterror();
    return "";
}

void write_png_file(const std::string& path, int w, int h, const std::vector<unsigned char>& px) {
    const std::string error = write_rgb8(path, w, h, px, nullptr, PngPacking::Small);
    if (!error.empty()) throw RenderError(path + ": cannot write a PNG: " + error);
}

std::vector<unsigned char> srgb8(const Image& image) {
    std::vector<unsigned char> px(image.rgb.size());
    for (size_t i = 0; i < px.size(); ++i) px[i] = encode(image.rgb[i]);
    return px;
}

}  // namespace

void write_png(const std::string& path, const Film& frame, const Vec3f& bg) {
    const Film film = crop_to_display(frame);
    std::vector<unsigned char> px(size_t(film.width) * size_t(film.height) * 3);
    for (size_t i = 0; i < size_t(film.width) * size_t(film.height); ++i) {
        const float* p = &film.rgba[4 * i];
        for (int c = 0; c < 3; ++c) px[3 * i + size_t(c)] = encode(p[c] + (1 - p[3]) * bg[c]);
    }
    write_png_file(path, film.width, film.height, px);
}

void write_png(const std::string& path, const Image& image) { write_png_file(path, image.width, image.height, srgb8(image)); }

std::vector<unsigned char> png_bytes(const Image& image) {
    return encode_png(srgb8(image), image.width, image.height, PngPacking::Fast, "a view");
}

std::vector<unsigned char> encode_png(const std::vector<unsigned char>& rgb8, int width, int height, PngPacking packing,
                                      const std::string& what) {
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);
    const std::string error = write_rgb8("image.png", width, height, rgb8, &memory, packing);
    if (!error.empty() || bytes.empty())
        throw RenderError("cannot encode " + what + " as a PNG: " + (error.empty() ? "no bytes written" : error));
    return bytes;
}

}  // namespace kao
