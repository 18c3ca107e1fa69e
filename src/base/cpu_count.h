// How many CPUs this process may run on: its CPU set (a container's cpuset, taskset, a farm
// slot's binding), not the machine's core count.
#pragma once

namespace kao {

// The CPUs in the calling thread's affinity mask (sched_getaffinity); the machine's hardware
// threads when the mask cannot be read; at least 1.
int usable_cpu_count();

}  // namespace kao
