// HeadRefit: the head model fitted again to a face's points [S4.7], on a thread of its own at a
// lower priority, so that `kao edit` answers moves and views (with the head it has) while the fit
// takes its second or two. The fit works on a copy of the face as read when it started; the
// session takes the result in once it is done (EditSession::take_refit).
#pragma once
#include "edit/face_preview.h"
#include <future>
#include <memory>
#include <thread>

namespace kao {

class HeadRefit {
public:
    // Starts fitting `face` (every point placed); `photos` outlives the refit.
    HeadRefit(FaceDescription face, DecodedPhotos& photos);
    ~HeadRefit();  // waits for the fit
    HeadRefit(const HeadRefit&) = delete;
    HeadRefit& operator=(const HeadRefit&) = delete;

    // The face whose points are being fitted.
    const FaceDescription& face() const { return face_; }
    // Ready once the fit is done; waiting on a copy needs no lock on the session.
    const std::shared_future<void>& done() const { return done_; }
    bool ready() const { return done_.wait_for(std::chrono::seconds(0)) == std::future_status::ready; }
    // The preview built with the fitted head (its error kept, as any FacePreview's), once ready.
    std::unique_ptr<FacePreview> take();

private:
    FaceDescription face_;
    std::promise<void> finished_;
    std::shared_future<void> done_;
    std::unique_ptr<FacePreview> result_;
    std::thread thread_;
};

}  // namespace kao
