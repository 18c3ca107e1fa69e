// Image input: OIIO reads RGB(A) as float; OpenColorIO converts it to the working space.
#include "io/image_input.h"
#include "base/error.h"
#include "base/warnings.h"
#include "io/color_config.h"
#include "io/exr_core_file.h"
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fcntl.h>
#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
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

// Why an image of this size is not decoded, or "".
std::string size_problem(long long width, long long height, int channels) {
    constexpr int kMaxChannels = 64;
    if (width <= 0 || height <= 0 || channels <= 0 || channels > kMaxChannels)
        return "the image's header claims " + std::to_string(width) + " x " + std::to_string(height) + " pixels of " +
               std::to_string(channels) + " channels: expected a positive size and 1 to 64 channels";
    if ((unsigned long long)width * (unsigned long long)height > max_image_pixels())
        return "the image is " + std::to_string(width) + " x " + std::to_string(height) +
               " pixels, more than kao's limit of " + std::to_string(max_image_pixels()) +
               " pixels (set KAO_MAX_IMAGE_PIXELS to raise it)";
    return "";
}

// The header's size against the limit, before any pixel is allocated.
void check_image_size(const OIIO::ImageSpec& spec, const std::string& file, const std::string& where) {
    const std::string why = size_problem(spec.width, spec.height, spec.nchannels);
    if (!why.empty()) throw InputError(file, where, why);
}

// An image file opened by OpenImageIO, or why not: `unreadable` is the reader's reason (the file cannot
// be opened or parsed), `too_large` a size_problem of its header.
struct OpenedImage {
    std::unique_ptr<OIIO::ImageInput> in;
    std::string unreadable, too_large;
};

// An EXR's headers are read by OpenEXRCore before OpenImageIO opens it (io/exr_core_file: OpenEXR's
// C++ reader, under OIIO, can spend seconds on a damaged header).
void check_exr_header(const ExrCoreFile& exr, OpenedImage& image) {
    if (!exr.opened()) {
        image.unreadable = exr.error();
        return;
    }
    for (int p = 0; p < exr.parts() && image.too_large.empty(); ++p) {
        const ExrWindow dw = exr.data_window(p);
        image.too_large = size_problem(dw.width(), dw.height(), int(exr.channels(p).size()));
    }
}

OpenedImage open_image_file(const std::string& path) {
    OpenedImage image;
    if (file_has_exr_magic(path)) check_exr_header(ExrCoreFile::open(path), image);
    if (!image.unreadable.empty() || !image.too_large.empty()) return image;
    image.in = OIIO::ImageInput::open(path);
    if (!image.in) {
        image.unreadable = oiio_error_line(OIIO::geterror());
        if (image.unreadable.empty()) image.unreadable = "not an image OpenImageIO reads";
    }
    return image;
}

// The opened image's reader; throws InputError(file, where) when there is none.
std::unique_ptr<OIIO::ImageInput> reader_of(OpenedImage image, const std::string& file, const std::string& where) {
    if (!image.too_large.empty()) throw InputError(file, where, image.too_large);
    if (!image.in) throw InputError(file, where, "cannot read the image: " + image.unreadable);
    return std::move(image.in);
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
        warn({file, where, what + ", rendered anyway (KAO_ACCEPT_DAMAGED_IMAGES=1)"});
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
    return read_rgb(reader_of(open_image_file(path), path, ""), color_space, color, path, "");
}

Image load_image_from_memory(const std::vector<unsigned char>& bytes, const std::string& format_hint,
                             const std::string& color_space, const ColorConfig& color, const std::string& file,
                             const std::string& where) {
    check_color_space(color_space, color, file);
    std::string ext = extension_of_mime(format_hint);
    if (ext.empty()) ext = std::filesystem::path(format_hint).extension().string();
    if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
    if (ext.empty()) ext = "png";  // glTF's images are PNG or JPEG; OIIO checks the bytes' signature
    OpenedImage image;
    if (has_exr_magic(bytes.data(), bytes.size())) check_exr_header(ExrCoreFile::open_memory(bytes.data(), bytes.size()), image);
    OIIO::Filesystem::IOMemReader memory(bytes.data(), bytes.size());
    if (image.unreadable.empty() && image.too_large.empty()) {
        const QuietStderr quiet;
        image.in = OIIO::ImageInput::open("memory." + ext, nullptr, &memory);
        if (!image.in) image.unreadable = oiio_error_line(OIIO::geterror());
    }
    return read_rgb(reader_of(std::move(image), file, where), color_space, color, file, where);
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

ImageHeaderSize image_header_size(const std::string& path) {
    const OpenedImage image = open_image_file(path);
    ImageHeaderSize size;
    size.error = image.too_large.empty() ? image.unreadable : image.too_large;
    if (!image.in) return size;
    size.width = image.in->spec().width;
    size.height = image.in->spec().height;
    size.error = size_problem(size.width, size.height, image.in->spec().nchannels);
    return size;
}

std::string image_open_error(const std::string& path) { return image_header_size(path).error; }

}  // namespace kao
