// The process's peak resident memory (Linux /proc/self/status VmHWM), logged per frame so a long
// batch's memory can be seen to stay flat (tools/bench --batch).
#pragma once

namespace kao {

// MiB; 0 where the kernel does not say.
double peak_rss_mb();

}  // namespace kao
