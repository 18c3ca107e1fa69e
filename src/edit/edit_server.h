// EditServer: `kao edit`'s HTTP side (cpp-httplib), bound to 127.0.0.1 only. It serves the
// embedded page and a small JSON API over one EditSession, one request at a time:
//   GET  /                    the page (index.html);   GET /page/NAME  its other files
//   GET  /api/state           EditSession::state()
//   POST /api/move            {"photo": "front"|"side", "name": LANDMARK, "x": PX, "y": PX} -> state
//   POST /api/undo, /api/redo, /api/save, /api/refit (the head fitted to the points again) -> state
//   GET  /api/view.png?yaw=DEG&pitch=DEG&view=textured|zebra&expression=NAME&weight=W
//   GET  /api/photo/front, /api/photo/side   the photos' files
// A bad request is 400 with {"error": message}; a view of a face that cannot be built yet is 409.
#pragma once
#include "edit/edit_session.h"
#include <memory>

namespace kao {

class EditServer {
public:
    explicit EditServer(EditSession& session);
    ~EditServer();
    EditServer(const EditServer&) = delete;
    EditServer& operator=(const EditServer&) = delete;

    // Binds 127.0.0.1:`port` (0: a free port); returns the port. InputError when it cannot.
    int bind(int port);
    // Answers requests until stop() (from another thread).
    void serve();
    void stop();

private:
    struct Routes;
    std::unique_ptr<Routes> routes_;
};

}  // namespace kao
