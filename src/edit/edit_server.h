// EditServer: `kao edit`'s HTTP side (cpp-httplib), bound to 127.0.0.1 only. It serves the
// embedded page and a small JSON API over one EditSession, one request at a time:
//   GET  /?token=TOKEN        the page (index.html);   GET /page/NAME  its other files
//   GET  /api/state           EditSession::state()
//   POST /api/move            {"photo": "front"|"side", "name": LANDMARK, "x": PX, "y": PX} -> state
//   POST /api/undo, /api/redo, /api/save -> state
//   POST /api/refit           the head fitted to the points again, in the background: answered
//                             when it is done, while other requests go on -> state
//   GET  /api/view.png?yaw=DEG&pitch=DEG&view=textured|zebra&expression=NAME&weight=W
//   GET  /api/photo/front, /api/photo/side   the photos' files
// Every request first passes the RequestGuard (Host, Origin, the session's token in X-Kao-Token,
// body size and type); a refusal is its 4xx with {"error": message} (and "token_refused": true for
// a missing or stale token), and the page's address with a bad token is a page saying to open
// the printed address. A bad request is 400 with {"error": message}; a view of a face that cannot
// be built yet is 409. A connection carries one request; one that sends nothing for
// kIdleSeconds is closed, and kConnectionThreads of them can be open at once.
#pragma once
#include "edit/edit_session.h"
#include "edit/request_guard.h"
#include <memory>
#include <string>

namespace kao {

class EditServer {
public:
    static constexpr int kConnectionThreads = 128;
    static constexpr int kIdleSeconds = 2;

    // `token`: the session's secret that the page's address carries (default: a new random one).
    explicit EditServer(EditSession& session, std::string token = new_session_token());
    ~EditServer();
    EditServer(const EditServer&) = delete;
    EditServer& operator=(const EditServer&) = delete;

    // Binds 127.0.0.1:`port` (0: a free port); returns the port. InputError when it cannot.
    int bind(int port);
    // The address to open, with the token (after bind): http://127.0.0.1:PORT/?token=TOKEN.
    std::string page_address() const;
    const std::string& token() const;
    // Answers requests until stop() (from another thread).
    void serve();
    void stop();

private:
    struct Routes;
    std::unique_ptr<Routes> routes_;
};

}  // namespace kao
