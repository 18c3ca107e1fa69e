// HeadRefit: the fit on its own thread, niced below the threads that answer the page.
#include "edit/head_refit.h"
#include <sys/resource.h>
#include <tbb/task_arena.h>
#include <unistd.h>

namespace kao {

HeadRefit::HeadRefit(FaceDescription face, DecodedPhotos& photos)
    : face_(std::move(face)), done_(finished_.get_future().share()) {
    thread_ = std::thread([this, &photos] {
        // This thread only (Linux nices threads one by one), and the fit's parallel parts kept on
        // it (an arena of one, which TBB's workers do not join): a drag's rebuild and view get
        // the cores first.
        setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10);
        tbb::task_arena alone(1);
        alone.execute([&] {
            try {
                result_ = std::make_unique<FacePreview>(face_, photos, true);
                finished_.set_value();
            } catch (...) {
                finished_.set_exception(std::current_exception());
            }
        });
    });
}

HeadRefit::~HeadRefit() { thread_.join(); }

std::unique_ptr<FacePreview> HeadRefit::take() {
    done_.get();  // rethrows what the fit threw
    return std::move(result_);
}

}  // namespace kao
