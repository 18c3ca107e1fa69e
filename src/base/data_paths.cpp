// The data folder: $KAO_DATA, else found from the running executable's own path.
#include "base/data_paths.h"
#include "base/error.h"
#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace kao {

namespace fs = std::filesystem;

std::string data_dir() {
    if (const char* env = std::getenv("KAO_DATA"); env && *env) return env;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);  // symbolic links to kao resolved
    if (ec) throw InputError("KAO_DATA", "", "cannot tell where the kao executable is (" + ec.message() +
                                                 "): set KAO_DATA to kao's data folder (share/kao)");
    const fs::path bin = exe.parent_path();
    const fs::path installed = bin.parent_path() / "share/kao", build_tree = bin / "share/kao";
    for (const fs::path& dir : {installed, build_tree})
        if (fs::is_directory(dir, ec)) return dir.string();
    throw InputError("KAO_DATA", "", "kao's data folder (its OCIO config, the head model) is neither " +
                                         installed.string() + " nor " + build_tree.string() +
                                         ": install kao (cmake --install) or set KAO_DATA to the folder");
}

std::string data_path(const std::string& relative) { return (fs::path(data_dir()) / relative).string(); }

}  // namespace kao
