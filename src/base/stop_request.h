// StopRequest: a request to stop long work early (a batch's SIGINT or SIGTERM), polled by the
// loops that take time (the integrator's tiles). Written from a signal handler, so a lock-free
// atomic; Stopped is what the polled work throws once it has seen the request.
#pragma once
#include <atomic>
#include <stdexcept>
#include <string>

namespace kao {

class StopRequest {
public:
    // Called from a signal handler (lock-free, async-signal-safe); the first signal is kept.
    void request(int signal) {
        int none = 0;
        signal_.compare_exchange_strong(none, signal);
    }
    bool requested() const { return signal_.load(std::memory_order_relaxed) != 0; }
    int signal() const { return signal_.load(); }

private:
    std::atomic<int> signal_{0};
    static_assert(std::atomic<int>::is_always_lock_free);
};

class Stopped : public std::runtime_error {
public:
    Stopped() : std::runtime_error("stopped on request") {}
};

// Throws Stopped when `stop` (may be null) has been requested.
inline void throw_if_stopped(const StopRequest* stop) {
    if (stop && stop->requested()) throw Stopped();
}

}  // namespace kao
