// Image error: how far one rendered frame is from a reference of the same frame, for the equal-
// error comparison of tools/bench --vs-cycles (tools/equal_error.py does the arithmetic). The sums
// run over the R, G and B channels of every pixel of the data window; the relative mean square
// error is squared_error / reference_square (the frame's error energy over its signal energy), so
// a background both leave black counts in neither.
#pragma once
#include <string>

namespace kao {

struct ImageError {
    double squared_error = 0;     // sum over pixels and channels of (image - reference)^2
    double reference_square = 0;  // sum of reference^2
    size_t values = 0;            // pixels x 3
    double relative_mse() const { return reference_square > 0 ? squared_error / reference_square : 0.0; }
};

// Throws InputError naming the file when either cannot be read, lacks R, G and B, or their sizes differ.
ImageError image_error(const std::string& image, const std::string& reference);

}  // namespace kao
