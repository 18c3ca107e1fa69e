// Atomic frame output with POSIX rename and fsync.
#include "batch/atomic_output.h"
#include "base/error.h"
#include <fcntl.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace kao {

namespace fs = std::filesystem;

namespace {
void sync_path(const std::string& path, bool directory) {
    const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
    if (fd < 0) return;
    const int rc = ::fsync(fd);
    const int err = errno;
    ::close(fd);
    if (rc != 0 && !directory) throw RenderError(path + ": cannot flush to disk: " + std::strerror(err));
}
}  // namespace

void make_parent_folder(const std::string& path) {
    const fs::path parent = fs::path(path).parent_path();
    if (parent.empty()) return;
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec) throw RenderError(parent.string() + ": cannot create the output folder: " + ec.message());
}

void write_atomically(const std::string& final_path, const std::function<void(const std::string&)>& write) {
    const fs::path target(final_path);
    const fs::path temp = target.parent_path() /
                          ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()));
    try {
        write(temp.string());
        sync_path(temp.string(), false);
        std::error_code ec;
        fs::rename(temp, target, ec);
        if (ec) throw RenderError(final_path + ": cannot move the finished frame into place: " + ec.message());
        sync_path(target.parent_path().empty() ? "." : target.parent_path().string(), true);
    } catch (...) {
        std::error_code ignored;
        fs::remove(temp, ignored);
        throw;
    }
}

}  // namespace kao
