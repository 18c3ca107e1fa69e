// The --resolution WxH option of the commands that take a shot: the format's size overridden.
#pragma once
#include "scene/shot.h"
#include <string>

namespace kao {

// InputError naming --resolution for anything but WIDTHxHEIGHT with both sides 1..kMaxImageSide
// and the frame, with the shot's overscan, within kMaxFramePixels (io/shot_limits.h).
void apply_resolution(const std::string& text, double overscan_percent, Format& format);

}  // namespace kao
