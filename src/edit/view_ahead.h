// ViewAhead: the view the page will ask for next, rendered as soon as the face is rebuilt
// (issue 29). The page asks for its view only once a move's answer is back; started at the
// rebuild, the render has had the time that answer took (the state, its JSON, the round trip)
// when the request comes. One render at a time, on a thread of its own: a newer build's job
// replaces one not yet started, and the last few are kept to be taken.
#pragma once
#include "edit/face_preview.h"
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace kao {

class ViewAhead {
public:
    using Png = std::vector<unsigned char>;
    using Render = std::function<Png()>;

    ViewAhead();
    ~ViewAhead();  // lets the render under way finish
    ViewAhead(const ViewAhead&) = delete;
    ViewAhead& operator=(const ViewAhead&) = delete;

    // Renders (`render`) the view `view` of build `generation` once the render under way is done.
    void start(unsigned long generation, const ViewRequest& view, Render render);
    // That PNG, once rendered, if it was started (its error rethrown); nullopt if it was not.
    std::optional<Png> take(unsigned long generation, const ViewRequest& view);

private:
    struct Job {
        unsigned long generation;
        ViewRequest view;
        Render render;  // emptied once run
        std::shared_ptr<std::promise<Png>> done;
        std::shared_future<Png> png;
    };
    void work();

    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<Job> jobs_;  // the last few, oldest first; at most one waiting to run (the back)
    bool stopping_ = false;
    std::thread worker_;
};

}  // namespace kao
