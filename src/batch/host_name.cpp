// The machine's name (POSIX gethostname).
#include "batch/host_name.h"
#include <unistd.h>

namespace kao {

std::string host_name() {
    char name[256] = {};
    return gethostname(name, sizeof(name) - 1) == 0 && name[0] ? std::string(name) : std::string("unknown");
}

}  // namespace kao
