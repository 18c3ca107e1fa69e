// The machine's name as the batch log and the EXR header give it (gethostname).
#pragma once
#include <string>

namespace kao {

// This machine's host name, or "unknown" when the system does not say.
std::string host_name();

}  // namespace kao
