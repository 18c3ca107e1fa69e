// Test support: scratch folders and captured program runs.
#include "support/run_tool.h"
#include <sys/wait.h>
#include <unistd.h>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <thread>
#include <fstream>
#include <sstream>

namespace kao::test {

namespace fs = std::filesystem;

ScratchDir::ScratchDir(const std::string& name)
    : path(fs::temp_directory_path() / ("kao_test_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
}

ScratchDir::~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
}

fs::path fresh_folder(const std::string& name) {
    const fs::path folder = fs::temp_directory_path() / ("kao_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(folder);
    fs::create_directories(folder);
    return folder;
}

std::string slurp(const fs::path& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

void write_file(const fs::path& p, const std::string& bytes) {
    std::ofstream f(p, std::ios::binary | std::ios::trunc);
    f.write(bytes.data(), std::streamsize(bytes.size()));
}

ToolRun run_tool(const std::string& binary, const std::string& args, const fs::path& dir) {
    const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
    const std::string cmd = binary + " " + args + " >" + out.string() + " 2>" + err.string();
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

BackgroundRun start_tool(const std::string& binary, const std::string& args, const fs::path& dir) {
    BackgroundRun run{-1, dir / "bg_stdout.txt", dir / "bg_stderr.txt"};
    const std::string cmd = "exec " + binary + " " + args + " >" + run.out.string() + " 2>" + run.err.string();
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    run.pid = int(pid);
    return run;
}

bool wait_for_output(const BackgroundRun& run, const std::string& text, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
        if (slurp(run.out).find(text) != std::string::npos) return true;
        siginfo_t info{};
        if (::waitid(P_PID, id_t(run.pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid != 0)
            return slurp(run.out).find(text) != std::string::npos;  // ended (left for wait_exit to reap)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
}

int wait_exit(const BackgroundRun& run, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int status = 0;
    while (::waitpid(pid_t(run.pid), &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > end) {
            ::kill(pid_t(run.pid), SIGKILL);
            ::waitpid(pid_t(run.pid), &status, 0);
            return -1;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
}

}  // namespace kao::test
