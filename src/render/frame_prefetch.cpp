// FramePrefetch: one TBB task preparing ahead of the frame being traced.
#include "render/frame_prefetch.h"

namespace kao {

FramePrefetch::~FramePrefetch() { task_.wait(); }

void FramePrefetch::start(int frame) {
    ahead_frame_ = frame;
    task_.run([this, frame] {
        try {
            ahead_ = renderer_.prepare(frame, stop_);
        } catch (...) {
            failed_ = std::current_exception();
        }
    });
}

PreparedFramePtr FramePrefetch::take(int frame, std::optional<int> next) {
    task_.wait();  // a frame prepared ahead, or prepared for nothing (a skipped frame)
    const bool ready = ahead_frame_ == frame;
    PreparedFramePtr mine = std::move(ahead_);
    const std::exception_ptr failed = failed_;
    ahead_frame_.reset();
    failed_ = nullptr;
    // The next one starts before this one is in hand, so the two overlap even when this frame
    // was not prepared ahead.
    if (next) start(*next);
    if (!ready) return renderer_.prepare(frame, stop_);
    if (failed) std::rethrow_exception(failed);
    return mine;
}

}  // namespace kao
