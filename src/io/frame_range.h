// Frame ranges as a user types them on the command line ("12", "1-100", "1-100x5", "1,5,9-12"),
// turned into the list of frames to render.
#pragma once
#include <string>
#include <vector>

namespace kao {

// The frames `text` names, in the order given, each frame once (its first occurrence kept).
// Items are separated by commas; an item is a frame, or "first-last" with an optional "xstep".
// Frames may be negative ("-5--1"). `source` names where the text came from ("--frames") for
// the InputError thrown on anything else: empty text or items, reversed ranges, steps below 1.
std::vector<int> parse_frame_range(const std::string& text, const std::string& source);

// The most frames one range text may expand to (a guard against typing 1-1000000000).
constexpr long long kMaxFramesInRange = 1000000;

}  // namespace kao
