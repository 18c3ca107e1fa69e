// --resolution: WIDTHxHEIGHT.
#include "cli/resolution_option.h"
#include "base/error.h"
#include "io/shot_limits.h"
#include <regex>

namespace kao {

Format parse_resolution(const std::string& text) {
    static const std::regex wxh("([0-9]{1,5})x([0-9]{1,5})");
    std::smatch m;
    const auto side_ok = [&](int side) { return side >= 1 && side <= kMaxImageSide; };
    if (!std::regex_match(text, m, wxh) || !side_ok(std::stoi(m[1])) || !side_ok(std::stoi(m[2])))
        throw InputError("--resolution", "",
                         "expected WIDTHxHEIGHT like 1920x1080, each side 1.." + std::to_string(kMaxImageSide) +
                             ", got \"" + text + "\"");
    return Format{std::stoi(m[1]), std::stoi(m[2]), 1.0};
}

void apply_resolution(const std::string& text, double overscan_percent, Format& format) {
    const Format size = parse_resolution(text);
    format.width = size.width;
    format.height = size.height;
    check_frame_pixels(format, overscan_percent, "--resolution", "");
}

}  // namespace kao
