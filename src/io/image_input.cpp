// Image input: OIIO reads RGB(A) as float; OpenColorIO converts it to the working space.
#include "io/image_input.h"
#include "base/error.h"
#include "io/color_config.h"
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fcntl.h>
#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

namespace kao {

namespace {

std::atomic<size_t> g_images_decoded{0};

// libpng and OIIO's PNG reader print their own lines on stderr when a file is cut short, besides
// the error OIIO returns; kao reports that error as its one message, so stderr is pointed at
// /dev/null while the pixels are read (images are read at start-up, before any thread renders).
class QuietStderr {
public:
    QuietStderr() : saved_(::dup(STDERR_FILENO)) {
        const int null = ::open("/dev/null", O_WRONLY);
        if (saved_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
        if (null >= 0) ::close(null);
    }
    ~QuietStderr() {
        if (saved_ < 0) return;
        ::dup2(saved_, STDERR_FILENO);
        ::close(saved_);
    }
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;

private:
    int saved_;
};

void check_color_space(const std::string& color_space, const ColorConfig& color, const std::string& file) {
    if (color.has_color_space(color_space)) return;
    std::vector<float> none;
    color.to_working(none, color_space, file);  // throws, naming the spaces the config has
}

// The header's size against the limit, before any pixel is allocated.
void check_image_size(const OIIO::ImageSpec& spec, const std::string& file, const std::string& where) {
    constexpr int kMaxChannels = 64;
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.nchannels > kMaxChannels)
        throw InputError(file, where, "the image's header claims " + std::to_string(spec.width) + " x " +
                                          std::to_string(spec.height) + " pixels of " + std::to_string(spec.nchannels) +
                                          " channels: expected a positive size and 1 to 64 channels");
    const unsigned long long pixels = (unsigned long long)spec.width * (unsigned long long)spec.height;
    if (pixels > max_image_pixels())
        throw InputError(file, where, "the image is " + std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                                          " pixels, more than kao's limit of " + std::to_string(max_image_pixels()) +
                                          " pixels (set KAO_MAX_IMAGE_PIXELS to raise it)");
}

// The opened image's first subimage as RGB (grey repeated, alpha dropped) in the working space.
Image read_rgb(std::unique_ptr<OIIO::ImageInput> in, const std::string& color_space, const ColorConfig& color,
               const std::string& file, const std::string& where) {
    const OIIO::ImageSpec spec = in->spec();
    check_image_size(spec, file, where);
    ++g_images_decoded;
    std::vector<float> all(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
    std::string why, damaged;
    {
        const QuietStderr quiet;
        if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data())) why = oiio_error_line(in->geterror());
        else damaged = oiio_error_line(in->geterror());  // read, but the decoder complained (libjpeg's warnings)
        in.reset();  // a reader closed with errors left prints them: inside the quiet scope
        OIIO::geterror();
    }
    if (!why.empty()) throw InputError(file, where, "cannot read the image's pixels: " + why);
    if (!damaged.empty()) {
        const std::string what = "the image's data is damaged (the decoder reported: " + damaged + ")";
        if (!damaged_images_accepted())
            throw InputError(file, where, what + "; set KAO_ACCEPT_DAMAGED_IMAGES=1 to render it anyway");
        std::cerr << "kao: warning: " << file << (where.empty() ? "" : ": " + where) << ": " << what
                  << ", rendered anyway (KAO_ACCEPT_DAMAGED_IMAGES=1)" << std::endl;
    }
    Image img;
    img.width = spec.width;
    img.height = spec.height;
    img.rgb.resize(size_t(img.width) * size_t(img.height) * 3);
    for (size_t i = 0; i < size_t(img.width) * size_t(img.height); ++i)
        for (int c = 0; c < 3; ++c) {
            const int from = spec.nchannels >= 3 ? c : 0;  // grey (and alpha): the grey three times
            const float v = all[i * size_t(spec.nchannels) + size_t(from)];
            img.rgb[3 * i + size_t(c)] = v;
        }
    color.to_working(img.rgb, color_space, file);
    return img;
}

// OpenImageIO picks its reader by the name's extension: one for a MIME type.
std::string extension_of_mime(const std::string& mime) {
    if (mime == "image/png") return "png";
    if (mime == "image/jpeg") return "jpg";
    if (mime == "image/webp") return "webp";
    if (mime == "image/ktx2") return "ktx2";
    return "";
}

}  // namespace

size_t images_decoded() { return g_images_decoded; }

size_t max_image_pixels() {
    constexpr size_t kDefault = size_t(8192) * 8192;
    const char* v = std::getenv("KAO_MAX_IMAGE_PIXELS");
    if (!v || !*v) return kDefault;
    char* end = nullptr;
    const unsigned long long n = std::strtoull(v, &end, 10);
    if (*end != '\0' || n == 0 || v[0] == '-')
        throw InputError("KAO_MAX_IMAGE_PIXELS", "", std::string("\"") + v + "\": expected a positive whole number of pixels");
    return size_t(n);
}

bool damaged_images_accepted() {
    const char* v = std::getenv("KAO_ACCEPT_DAMAGED_IMAGES");
    return v && std::string(v) == "1";
}

Image load_image(const std::string& path, const std::string& color_space, const ColorConfig& color) {
    check_color_space(color_space, color, path);
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw InputError(path, "", "cannot read the image: " + oiio_error_line(OIIO::geterror()));
    return read_rgb(std::move(in), color_space, color, path, "");
}

Image load_image_from_memory(const std::vector<unsigned char>& bytes, const std::string& format_hint,
                             const std::string& color_space, const ColorConfig& color, const std::string& file,
                             const std::string& where) {
    check_color_space(color_space, color, file);
    std::string ext = extension_of_mime(format_hint);
    if (ext.empty()) ext = std::filesystem::path(format_hint).extension().string();
    if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
    if (ext.empty()) ext = "png";  // glTF's images are PNG or JPEG; OIIO checks the bytes' signature
    OIIO::Filesystem::IOMemReader memory(bytes.data(), bytes.size());
    std::unique_ptr<OIIO::ImageInput> in;
    {
        const QuietStderr quiet;
        in = OIIO::ImageInput::open("memory." + ext, nullptr, &memory);
    }
    if (!in) throw InputError(file, where, "cannot read the image: " + oiio_error_line(OIIO::geterror()));
    return read_rgb(std::move(in), color_space, color, file, where);
}

std::string oiio_error_line(const std::string& text) {
    std::string line;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t end = std::min(text.find('\n', start), text.size());
        if (end > start) line += (line.empty() ? "" : "; ") + text.substr(start, end - start);
        start = end + 1;
    }
    return line;
}

std::string image_open_error(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (in) return "";
    const std::string why = oiio_error_line(OIIO::geterror());
    return why.empty() ? "not an image OpenImageIO reads" : why;
}

}  // namespace kao
