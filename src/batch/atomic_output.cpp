// Atomic frame output with POSIX rename and fsync.
#include "batch/atomic_output.h"
#include "base/error.h"
#include "batch/stop_signals.h"
#include <fcntl.h>
#include <signal.h>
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

std::string host_name() {
    char buf[256] = {};
    if (::gethostname(buf, sizeof buf - 1) != 0) return "host";
    return buf;
}

// ".NAME.tmp-HOST-" : the prefix of every temporary file of `target`.
std::string temp_prefix(const fs::path& target) { return "." + target.filename().string() + ".tmp-" + host_name() + "-"; }

fs::path folder_of(const fs::path& p) { return p.parent_path().empty() ? fs::path(".") : p.parent_path(); }

}  // namespace

void write_atomically(const std::string& final_path, const std::function<void(const std::string&)>& write) {
    const fs::path target(final_path);
    const fs::path temp = folder_of(target) / (temp_prefix(target) + std::to_string(::getpid()));
    const PendingTempFile pending(temp.string());
    try {
        write(temp.string());
        sync_path(temp.string(), false);
        std::error_code ec;
        fs::rename(temp, target, ec);
        if (ec) throw RenderError(final_path + ": cannot move the finished frame into place: " + ec.message());
        sync_path(folder_of(target).string(), true);
    } catch (...) {
        std::error_code ignored;
        fs::remove(temp, ignored);
        throw;
    }
}

int remove_stale_temp_files(const std::string& final_path) {
    const fs::path target(final_path);
    const std::string prefix = temp_prefix(target);
    int removed = 0;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(folder_of(target), ec)) {
        const std::string name = e.path().filename().string();
        if (name.rfind(prefix, 0) != 0) continue;
        const std::string pid_text = name.substr(prefix.size());
        if (pid_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
        const pid_t pid = pid_t(std::stol(pid_text));
        if (pid == ::getpid() || (::kill(pid, 0) == 0 || errno != ESRCH)) continue;  // its writer may be alive
        std::error_code ignored;
        if (fs::remove(e.path(), ignored)) ++removed;
    }
    return removed;
}

void check_output_folder(const std::string& path) {
    const fs::path folder = folder_of(fs::path(path));
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) throw InputError(path, "", "cannot create the output folder \"" + folder.string() + "\": " + ec.message());
    const fs::path probe = folder / (".kao-write-test-" + std::to_string(::getpid()));
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd < 0)
        throw InputError(path, "", "cannot write in the output folder \"" + folder.string() + "\": " + std::strerror(errno));
    ::close(fd);
    ::unlink(probe.c_str());
}

}  // namespace kao
