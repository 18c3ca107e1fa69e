// The process's resident memory now and at its peak (Linux /proc/self/status VmRSS and VmHWM),
// logged per frame so a long batch's memory can be seen to stay flat (tools/bench --batch).
#pragma once

namespace kao {

// MiB; 0 where the kernel does not say.
double peak_rss_mb();
double rss_mb();

}  // namespace kao
