// Stop signals of a batch: SIGINT and SIGTERM ask the batch to stop (the frame in progress is
// abandoned within a tile's time, its temporary file removed, finished frames kept, exit code
// 128 + signal); a second one exits at once, removing the temporary file being written. SIGXFSZ
// (a file-size limit, `ulimit -f`) is ignored so that a write past it fails with an error the
// batch reports instead of killing the process.
//
// A signal handler has to reach process-wide state; this file holds all of it: the StopRequest
// the handlers set and the path of the temporary file being written.
#pragma once
#include "base/stop_request.h"
#include <string>

namespace kao {

// Installs the handlers (once per process) and returns the request they set.
StopRequest& install_stop_signals();

// While alive, names the temporary file a second signal removes before exiting.
class PendingTempFile {
public:
    explicit PendingTempFile(const std::string& path);
    ~PendingTempFile();
    PendingTempFile(const PendingTempFile&) = delete;
    PendingTempFile& operator=(const PendingTempFile&) = delete;
};

}  // namespace kao
