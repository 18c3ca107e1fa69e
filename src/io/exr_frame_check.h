// Whether a frame already at its final path is complete, the check behind `kao render --resume`:
// the EXR opens, its header is whole, its display window is the shot's format, it holds exactly
// the channels the shot writes, and every scanline of every part decodes. A frame cut short by a
// killed writer, a full disk or a copy gone wrong fails one of these and is rendered again.
#pragma once
#include "scene/shot.h"
#include <string>
#include <vector>

namespace kao {

// What a finished frame of the shot looks like.
struct ExpectedFrame {
    int display_width = 0, display_height = 0;
    std::vector<std::string> channels;  // sorted: R, G, B, A and the selected AOVs' channels
};
ExpectedFrame expected_frame(const Format& format, const AovSelection& aovs);

struct FrameCheck {
    bool complete = false;
    std::string problem;  // why not: "missing", "truncated or corrupt: ...", "has channels ..."
};

// Reads the whole file (scanline blocks at a time, so memory stays small).
FrameCheck check_exr_frame(const std::string& path, const ExpectedFrame& expected);

}  // namespace kao
