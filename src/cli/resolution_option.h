// The --resolution WxH option of the commands that take a shot: the format's size overridden.
#pragma once
#include "scene/shot.h"
#include <string>

namespace kao {

// InputError naming --resolution for anything but WIDTHxHEIGHT with both at least 1.
void apply_resolution(const std::string& text, Format& format);

}  // namespace kao
