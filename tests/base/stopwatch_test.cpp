// Tests for Stopwatch: elapsed seconds grow, a lap starts the count again.
#include "base/stopwatch.h"
#include <gtest/gtest.h>
#include <thread>

namespace kao {
namespace {

// Waits until the stopwatch has seen time pass (steady_clock's tick is far below a millisecond).
void wait_past(const Stopwatch& s, double seconds) {
    while (s.seconds() <= seconds) std::this_thread::sleep_for(std::chrono::microseconds(50));
}

TEST(Stopwatch, SecondsGrowFromTheStart) {
    const Stopwatch s;
    const double first = s.seconds();
    EXPECT_GE(first, 0.0);
    wait_past(s, first);
    const double second = s.seconds();
    EXPECT_GT(second, first);
    EXPECT_GE(s.seconds(), second);
    EXPECT_GE(s.nanoseconds(), int64_t(second * 1e9) - 1);
}

TEST(Stopwatch, LapReturnsTheTimeSoFarAndStartsAgain) {
    Stopwatch s;
    wait_past(s, 0.002);
    const double lap = s.lap();
    EXPECT_GT(lap, 0.002);
    // Counted from the lap now, not from the construction.
    EXPECT_LT(s.seconds(), lap);
    wait_past(s, 0.0);
    const double next = s.lap();
    EXPECT_GT(next, 0.0);
    EXPECT_LE(s.seconds(), next + lap);
}

TEST(Stopwatch, RestartCountsFromNow) {
    Stopwatch s;
    wait_past(s, 0.002);
    s.restart();
    EXPECT_LT(s.seconds(), 0.002);
}

}  // namespace
}  // namespace kao
