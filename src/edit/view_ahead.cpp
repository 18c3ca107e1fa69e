// ViewAhead: one worker thread, the newest job next.
#include "edit/view_ahead.h"

namespace kao {

namespace {

constexpr size_t kKept = 3;  // jobs kept to be taken: the one rendering, the one waiting, the last done

}  // namespace

ViewAhead::ViewAhead() : worker_([this] { work(); }) {}

ViewAhead::~ViewAhead() {
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_one();
    worker_.join();
}

void ViewAhead::start(unsigned long generation, const ViewRequest& view, Render render) {
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (!jobs_.empty() && jobs_.back().render) jobs_.pop_back();  // waiting still: a newer build replaces it
        auto done = std::make_shared<std::promise<Png>>();
        jobs_.push_back(Job{generation, view, std::move(render), done, done->get_future().share()});
        while (jobs_.size() > kKept) jobs_.pop_front();
    }
    wake_.notify_one();
}

std::optional<ViewAhead::Png> ViewAhead::take(unsigned long generation, const ViewRequest& view) {
    std::shared_future<Png> png;
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        for (const Job& j : jobs_)
            if (j.generation == generation && j.view == view) png = j.png;
    }
    if (!png.valid()) return std::nullopt;
    return png.get();
}

void ViewAhead::work() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        wake_.wait(lock, [this] { return stopping_ || (!jobs_.empty() && jobs_.back().render); });
        if (stopping_) return;
        Render render = std::move(jobs_.back().render);
        jobs_.back().render = nullptr;
        const std::shared_ptr<std::promise<Png>> done = jobs_.back().done;
        lock.unlock();
        try {
            done->set_value(render());
        } catch (...) {
            done->set_exception(std::current_exception());
        }
        lock.lock();
    }
}

}  // namespace kao
