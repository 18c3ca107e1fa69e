// FramePrefetch: a run of frames' next frame prepared (evaluated, diced, its BVH built:
// FrameRenderer::prepare) as a TBB task while the current one is traced, in the same thread
// pool (a thread of its own oversubscribed the cores: no faster than frame after frame). A face's rebuild is
// mostly one thread's work; the trace's tiles fill the other cores around it. Used by
// FrameRenderer::render_run and by kao render's batch, whose frames may be skipped (resume) or
// fail one by one: a frame asked for that is not the one prepared ahead is prepared then, and what
// the preparation threw comes out of take() for that frame alone.
#pragma once
#include "render/frame_renderer.h"
#include <tbb/task_group.h>
#include <exception>
#include <optional>

namespace kao {

class FramePrefetch {
public:
    FramePrefetch(const FrameRenderer& renderer, const StopRequest* stop) : renderer_(renderer), stop_(stop) {}
    // Waits for a preparation still running.
    ~FramePrefetch();
    FramePrefetch(const FramePrefetch&) = delete;
    FramePrefetch& operator=(const FramePrefetch&) = delete;

    // Frame `frame` prepared: the one started ahead when it is that frame, else prepared now;
    // then `next` (when given) starts preparing.
    PreparedFramePtr take(int frame, std::optional<int> next);

private:
    void start(int frame);

    const FrameRenderer& renderer_;
    const StopRequest* stop_;
    std::optional<int> ahead_frame_;  // the frame the task prepares (or prepared)
    tbb::task_group task_;
    PreparedFramePtr ahead_;           // its result once the task is waited for,
    std::exception_ptr failed_;        // or what it threw
};

}  // namespace kao
