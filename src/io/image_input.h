// Image input through OpenImageIO: a photo or texture read into a scene-linear Image, converted
// from its declared colour space by OpenColorIO (ColorConfig: "sRGB", "linear", "raw", or any
// space of the config).
#pragma once
#include "io/color_config.h"
#include "image/image.h"
#include <string>
#include <vector>

namespace kao {

// Throws InputError naming the file when it cannot be read or the colour space is unknown, when
// its header claims more pixels than max_image_pixels() (checked before anything is allocated: a
// damaged or hostile header cannot exhaust memory), or when the decoder reports damaged data (a
// JPEG's corrupt entropy-coded segment decodes to garbage without failing) unless
// damaged_images_accepted(), which turns that into a warning on stderr.
Image load_image(const std::string& path, const std::string& color_space,
                 const ColorConfig& color = ColorConfig::default_config());

// An encoded image held in memory (a glTF's embedded texture): `format_hint` is its MIME type or a
// file name whose extension says the format. Errors are InputError(file, where, ...).
Image load_image_from_memory(const std::vector<unsigned char>& bytes, const std::string& format_hint,
                             const std::string& color_space, const ColorConfig& color, const std::string& file,
                             const std::string& where);

// The largest image kao decodes, in pixels: $KAO_MAX_IMAGE_PIXELS, or 67108864 (8192 x 8192, 1 GiB
// as float RGBA) when it is unset. A value that is not a positive integer is an InputError.
size_t max_image_pixels();
// Whether $KAO_ACCEPT_DAMAGED_IMAGES is set to 1: damaged image data is then a warning.
bool damaged_images_accepted();

// How many images this process has decoded (files and in-memory ones): what a test counts to
// hold a command to decoding each photo once (io/decoded_photos).
size_t images_decoded();

// The image's size from its header (no pixel decoded), or why it is refused: it cannot be opened,
// or its header claims a size beyond max_image_pixels(). An EXR's headers are read by OpenEXRCore
// first (io/exr_core_file), so a damaged one is refused at once.
struct ImageHeaderSize {
    int width = 0, height = 0;
    std::string error;  // "" when the image can be read
};
ImageHeaderSize image_header_size(const std::string& path);

// image_header_size(path).error: for checking a file named in a shot before anything renders.
std::string image_open_error(const std::string& path);

// OpenImageIO's error text (its messages joined by newlines) as one line, for kao's one-line
// messages.
std::string oiio_error_line(const std::string& text);

}  // namespace kao
