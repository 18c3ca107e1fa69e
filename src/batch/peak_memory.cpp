// Peak resident memory from /proc/self/status.
#include "batch/peak_memory.h"
#include <fstream>
#include <sstream>
#include <string>

namespace kao {

double peak_rss_mb() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("VmHWM:", 0) != 0) continue;
        std::istringstream in(line.substr(6));
        double kib = 0;
        in >> kib;
        return kib / 1024.0;
    }
    return 0;
}

}  // namespace kao
