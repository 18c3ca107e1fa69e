// The --resolution WxH option of the commands that take a shot: the format's size overridden.
#pragma once
#include "scene/shot.h"
#include <string>

namespace kao {

// The size --resolution asks for: InputError naming it for anything but WIDTHxHEIGHT with both
// sides 1..kMaxImageSide. Read before the shot is loaded, so a typo is found at once.
Format parse_resolution(const std::string& text);
// The format resized, with the frame (and the shot's overscan) within kMaxFramePixels
// (io/shot_limits.h); InputError naming --resolution if not.
void apply_resolution(const std::string& text, double overscan_percent, Format& format);

}  // namespace kao
