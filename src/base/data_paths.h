// Where kao finds the data it reads at run time (its OCIO config, the head model): one folder,
// laid out as the repository's scenes/ folder, found without any path compiled into the binary.
#pragma once
#include <string>

namespace kao {

// The data folder: $KAO_DATA when set; else share/kao beside the executable's folder (an
// installed tree: PREFIX/bin/kao and PREFIX/share/kao); else share/kao in the executable's own
// folder (the build tree's: a link to the source tree's scenes/). An InputError naming KAO_DATA
// and the places looked in when none of them is there.
std::string data_dir();

// `relative` (e.g. "ocio/config.ocio") in the data folder.
std::string data_path(const std::string& relative);

}  // namespace kao
