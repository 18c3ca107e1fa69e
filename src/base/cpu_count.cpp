// usable_cpu_count: CPU_COUNT of the affinity mask, sized for machines beyond CPU_SETSIZE.
#include "base/cpu_count.h"
#include <sched.h>
#include <algorithm>
#include <cerrno>
#include <thread>

namespace kao {

int usable_cpu_count() {
    for (int cpus = CPU_SETSIZE; cpus <= (1 << 16); cpus *= 2) {
        cpu_set_t* set = CPU_ALLOC(cpus);
        if (!set) break;
        const size_t size = CPU_ALLOC_SIZE(cpus);
        CPU_ZERO_S(size, set);
        const bool read = sched_getaffinity(0, size, set) == 0;
        const int count = read ? CPU_COUNT_S(size, set) : 0, error = read ? 0 : errno;
        CPU_FREE(set);
        if (read) return std::max(1, count);
        if (error != EINVAL) break;  // EINVAL: the kernel's mask is larger than this set
    }
    return std::max(1, int(std::thread::hardware_concurrency()));
}

}  // namespace kao
