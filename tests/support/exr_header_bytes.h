// Test support: an EXR file's header edited in its bytes, to make the damaged and lying headers
// that the readers must refuse (issue 16) from a frame kao wrote.
#pragma once
#include <string>

namespace kao::test {

// `exr` (a whole single-part file's bytes) with its header's dataWindow attribute set to the box
// (min_x, min_y)-(max_x, max_y); nothing else changes, so the chunks no longer match it.
std::string with_exr_data_window(std::string exr, int min_x, int min_y, int max_x, int max_y);

}  // namespace kao::test
