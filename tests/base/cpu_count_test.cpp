// usable_cpu_count: the CPUs the affinity mask allows (what taskset, a container's cpuset or a
// farm slot gives), not the machine's.
#include "base/cpu_count.h"
#include <gtest/gtest.h>
#include <sched.h>

namespace kao {
namespace {

TEST(CpuCount, IsTheAffinityMasksCpus) {
    cpu_set_t all;
    CPU_ZERO(&all);
    ASSERT_EQ(sched_getaffinity(0, sizeof all, &all), 0);
    EXPECT_EQ(usable_cpu_count(), CPU_COUNT(&all));
    int first = 0;
    while (!CPU_ISSET(first, &all)) ++first;
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(first, &one);
    ASSERT_EQ(sched_setaffinity(0, sizeof one, &one), 0);
    EXPECT_EQ(usable_cpu_count(), 1);
    ASSERT_EQ(sched_setaffinity(0, sizeof all, &all), 0);
    EXPECT_EQ(usable_cpu_count(), CPU_COUNT(&all));
}

}  // namespace
}  // namespace kao
