// The render limits' checks (io/shot_limits.h).
#include "io/shot_limits.h"
#include "base/error.h"
#include "image/overscan.h"
#include <cmath>
#include <sstream>

namespace kao {

long long frame_pixels(const Format& format, double overscan_percent) {
    const long long ox = overscan_pixels(format.width, overscan_percent);
    const long long oy = overscan_pixels(format.height, overscan_percent);
    return (format.width + 2 * ox) * (format.height + 2 * oy);
}

void check_frame_pixels(const Format& format, double overscan_percent, const std::string& file,
                        const std::string& where) {
    const long long pixels = frame_pixels(format, overscan_percent);
    if (pixels <= kMaxFramePixels) return;
    std::string what = "a frame of at most " + std::to_string(kMaxFramePixels) + " pixels (8192 x 4320), got " +
                       std::to_string(format.width) + " x " + std::to_string(format.height);
    std::ostringstream overscan;
    overscan << overscan_percent;
    if (overscan_percent > 0) what += " with " + overscan.str() + "% overscan per side";
    throw InputError(file, where, "expected " + what + " = " + std::to_string(pixels) + " pixels");
}

}  // namespace kao
