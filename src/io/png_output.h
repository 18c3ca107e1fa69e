// PNG output for inspection images and previews: an sRGB 8-bit file from scene-linear pixels
// (the sRGB curve; OCIO display views come with the colour issue).
#pragma once
#include "image/film.h"
#include "image/image.h"
#include <string>
#include <vector>

namespace kao {

// A film's display window (the overscan cropped) composited over a flat background (scene-linear RGB).
void write_png(const std::string& path, const Film& film, const Vec3f& background);
void write_png(const std::string& path, const Image& image);
// The same pixels as a PNG made in memory for speed over size (kao edit's views: a 320 px view
// in about 3 ms where the file takes 7).
std::vector<unsigned char> png_bytes(const Image& image);

// How a PNG made in memory is packed: Small, OpenImageIO's defaults (as its files are); Fast, the
// fastest deflate and no row filter (a third of the time).
enum class PngPacking { Small, Fast };
// 8-bit RGB pixels, row after row from the top, as the bytes of a PNG file, made in memory.
// `what` names the image in the RenderError of a failure ("cannot encode <what> as a PNG: ...").
std::vector<unsigned char> encode_png(const std::vector<unsigned char>& rgb8, int width, int height, PngPacking packing,
                                      const std::string& what);

}  // namespace kao
