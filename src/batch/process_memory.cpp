// Resident memory from /proc/self/status.
#include "batch/process_memory.h"
#include <fstream>
#include <sstream>
#include <string>

namespace kao {

namespace {

// A "Name:   123 kB" line of /proc/self/status, in MiB.
double status_mb(const std::string& name) {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind(name, 0) != 0) continue;
        std::istringstream in(line.substr(name.size()));
        double kib = 0;
        in >> kib;
        return kib / 1024.0;
    }
    return 0;
}

}  // namespace

double peak_rss_mb() { return status_mb("VmHWM:"); }
double rss_mb() { return status_mb("VmRSS:"); }

}  // namespace kao
