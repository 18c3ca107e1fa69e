// Render batch: renders a list of frames of a loaded shot to an output pattern, one after another,
// each written atomically (batch/atomic_output.h) on a thread of its own while the next frame
// renders, and logged (batch/batch_log.h) once it is in place. With `resume`,
// a frame whose file is already complete (io/exr_frame_check.h) is skipped and an incomplete one
// rendered again. A failed frame is reported and the batch goes on; a stop request (SIGINT,
// SIGTERM) abandons the frame in progress and ends the batch. Frames do not depend on each other
// or on the batch they are in: a frame renders the same alone, in a range, on any thread count.
#pragma once
#include "base/stop_request.h"
#include "batch/batch_log.h"
#include "batch/loaded_shot.h"
#include "io/preview_output.h"
#include "scene/exr_compression.h"
#include <string>
#include <vector>

namespace kao {

struct BatchOptions {
    std::vector<int> frames;
    std::string output_pattern;
    ExrCompression compression = ExrCompression::Zip;
    PreviewSettings preview;            // dailies beside the EXRs (none by default)
    bool resume = false;                // skip frames already complete at their final paths
    const StopRequest* stop = nullptr;  // polled between frames and inside them
};

BatchTotals render_batch(const LoadedShot& shot, const BatchOptions& options, BatchLog& log);

}  // namespace kao
