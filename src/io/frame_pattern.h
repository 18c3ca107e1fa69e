// Output file patterns: where the frame number goes in a name like "renders/demo.####.exr" or
// "demo.%04d.exr".
#pragma once
#include <string>

namespace kao {

// Frame tokens: a run of '#' (zero-padded to the run's length, "####" -> 0012) or a printf-style
// "%d", "%4d" (space-padded to 4) or "%04d" (zero-padded to 4). Padding follows printf, so a
// negative frame's '-' counts in the width ("####" -> -012). A '%' that does not start such a
// token is malformed: these functions throw an InputError with no file (the message quotes the
// pattern); callers that know where the pattern came from rethrow it with that source.

// Whether the pattern has at least one frame token.
bool has_frame_token(const std::string& pattern);

// The pattern with its LAST frame token replaced by `frame`; unchanged if it has no token.
std::string expand_frame_pattern(const std::string& pattern, int frame);

}  // namespace kao
