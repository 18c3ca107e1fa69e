// Render batch: renders a list of frames of a shot to an output pattern, one after another,
// each written atomically, with one progress line per finished frame. A failed frame is
// reported and the batch goes on; the summary says which failed.
#pragma once
#include "io/preview_output.h"
#include "scene/shot.h"
#include <iosfwd>
#include <string>
#include <vector>

namespace kao {

struct BatchOptions {
    std::vector<int> frames;
    std::string output_pattern;
    std::string compression = "zip";
    PreviewSettings preview;  // dailies beside the EXRs (none by default)
};

struct BatchSummary {
    int done = 0;
    std::vector<int> failed;
    double wall_seconds = 0;
};

BatchSummary render_batch(const Shot& shot, const BatchOptions& options, std::ostream& log);

}  // namespace kao
