// --resolution: WIDTHxHEIGHT.
#include "cli/resolution_option.h"
#include "base/error.h"
#include <regex>

namespace kao {

void apply_resolution(const std::string& text, Format& format) {
    static const std::regex wxh("([0-9]{1,5})x([0-9]{1,5})");
    std::smatch m;
    if (!std::regex_match(text, m, wxh) || std::stoi(m[1]) < 1 || std::stoi(m[2]) < 1)
        throw InputError("--resolution", "", "expected WIDTHxHEIGHT like 1920x1080, got \"" + text + "\"");
    format.width = std::stoi(m[1]);
    format.height = std::stoi(m[2]);
}

}  // namespace kao
