// Stopwatch: wall-clock seconds (steady_clock) since it started or since its last lap.
#pragma once
#include <chrono>
#include <cstdint>

namespace kao {

class Stopwatch {
public:
    using Clock = std::chrono::steady_clock;

    Stopwatch() : start_(Clock::now()) {}

    // Seconds since the start (construction, the last restart() or the last lap()).
    double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
    // The same in whole nanoseconds, for totals summed across threads in an integer atomic.
    int64_t nanoseconds() const {
        return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start_).count();
    }
    // Seconds since the start, and starts again from now: consecutive laps time consecutive stages.
    double lap() {
        const Clock::time_point now = Clock::now();
        const double s = std::chrono::duration<double>(now - start_).count();
        start_ = now;
        return s;
    }
    void restart() { start_ = Clock::now(); }

private:
    Clock::time_point start_;
};

}  // namespace kao
