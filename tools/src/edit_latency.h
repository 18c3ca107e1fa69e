// tools/bench --edit [FACE.json] [--moves N]: how long `kao edit` takes from a moved point to the
// rebuilt face's view, as the page sees it: kao edit's server on 127.0.0.1 (a free port) over the
// face, and a client that moves one landmark after another by a few pixels and back (POST
// /api/move), each followed by the view the page asks for then (GET /api/view.png, the front at
// the default size). One JSON line: edit_move_to_view_seconds_p95 and its median, the move and
// the view apart, and the same series while the head refits in the background (POST /api/refit)
// as the page asks after a pause. The face file is never written.
#pragma once
#include <string>

namespace kao {

struct EditLatencyOptions {
    std::string face = "scenes/faces/lee/face.json";
    int moves = 60;  // timed moves in each series, after two untimed ones
};

// Returns the exit code (2: bad input, with one message on stderr).
int run_edit_latency(const EditLatencyOptions& options);

}  // namespace kao
