// FrameRate: frames per second as an exact rational (25/1, 30000/1001 ...), so frame times and
// the EXR framesPerSecond attribute are exact.
#pragma once

namespace kao {

struct FrameRate {
    int numerator = 25;
    int denominator = 1;
    double fps() const { return double(numerator) / double(denominator); }
    // Seconds from frame 0 to `frame` (frames may be fractional: motion-blur sample times).
    double seconds(double frame) const { return frame * double(denominator) / double(numerator); }
};

}  // namespace kao
