// Stop signals with sigaction; only async-signal-safe calls (unlink, _exit) in the handler.
#include "batch/stop_signals.h"
#include <signal.h>
#include <unistd.h>
#include <atomic>
#include <cstring>

namespace kao {

namespace {

StopRequest g_stop;
// The pending temporary file, as a fixed buffer the handler may read; `g_has_temp` publishes it.
char g_temp_path[4096];
std::atomic<bool> g_has_temp{false};

void on_stop_signal(int sig) {
    if (g_stop.requested()) {  // the second signal: leave now
        if (g_has_temp.load()) ::unlink(g_temp_path);
        ::_exit(128 + sig);
    }
    g_stop.request(sig);
}

}  // namespace

StopRequest& install_stop_signals() {
    static const bool installed = [] {
        struct sigaction sa;
        std::memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_stop_signal;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, nullptr);
        sigaction(SIGTERM, &sa, nullptr);
        signal(SIGXFSZ, SIG_IGN);
        return true;
    }();
    (void)installed;
    return g_stop;
}

PendingTempFile::PendingTempFile(const std::string& path) {
    if (path.size() >= sizeof g_temp_path) return;  // too long to hold: a second signal leaves it
    g_has_temp.store(false);
    std::memcpy(g_temp_path, path.c_str(), path.size() + 1);
    g_has_temp.store(true);
}

PendingTempFile::~PendingTempFile() { g_has_temp.store(false); }

}  // namespace kao
