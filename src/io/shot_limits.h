// The limits on what a shot file, or the command line over it, may ask of a render: each keeps one
// bad number from exhausting the machine's memory or time before the first frame starts (issue 16:
// a pixel aspect of 9.2e18 grew a 64x36 render to 24 GB). Every limit is documented in the
// README's "Limits" table; a value outside one is an InputError naming the file or option.
#pragma once
#include "scene/shot.h"
#include <string>

namespace kao {

constexpr int kMaxImageSide = 16384;               // a frame's width or height
constexpr long long kMaxFramePixels = 8192LL * 4320;  // a frame's pixels, overscan included (8K DCI)
constexpr int kMaxSamples = 65536;                 // samples per pixel
constexpr double kMinDicingRatePx = 0.25;          // triangle edge length in pixels: 16 times finer than 1
constexpr double kMaxFilterWidthPx = 16;           // pixel filter support
constexpr double kMinOffscreenDicingScale = 1, kMaxOffscreenDicingScale = 1000;
constexpr long long kMaxShotFrames = 1000000;      // a shot's frame range (11 hours at 25 fps)
constexpr int kMaxExpressionsPerFace = 256;        // distinct expressions one face's animation names
constexpr int kMaxTextureSide = 8192;              // a baked texture's side (kao export)

// The film a format and overscan make, in pixels (each side grows by the overscan on both ends).
long long frame_pixels(const Format& format, double overscan_percent);

// Throws InputError(file, where, ...) when the format's frame, with the overscan, has more than
// kMaxFramePixels pixels; `file` and `where` name what set the size (the shot's "/format", or
// "--resolution").
void check_frame_pixels(const Format& format, double overscan_percent, const std::string& file,
                        const std::string& where);

}  // namespace kao
