// Test support for the integration tests: a scratch folder removed when the test ends, and
// running one of kao's programs with its output captured.
#pragma once
#include <filesystem>
#include <string>

namespace kao::test {

struct ScratchDir {
    std::filesystem::path path;
    explicit ScratchDir(const std::string& name);
    ~ScratchDir();
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    std::filesystem::path operator/(const std::string& p) const { return path / p; }
    operator const std::filesystem::path&() const { return path; }
};

// An empty folder `name` under the test temp folder (emptied if it was there); left for the next run.
std::filesystem::path fresh_folder(const std::string& name);

struct ToolRun {
    int code;  // the exit code, -1 if the program did not exit normally
    std::string out, err;
};

// Runs `binary args` with stdout and stderr captured in files under `dir`.
ToolRun run_tool(const std::string& binary, const std::string& args, const std::filesystem::path& dir);

std::string slurp(const std::filesystem::path& p);
// Writes `bytes` to `p` as they are (binary), replacing what was there.
void write_file(const std::filesystem::path& p, const std::string& bytes);

// A program started in the background (for signal tests): its pid is the program's own.
struct BackgroundRun {
    int pid = -1;
    std::filesystem::path out, err;
};
BackgroundRun start_tool(const std::string& binary, const std::string& args, const std::filesystem::path& dir);
// Waits until the run's stdout contains `text`, up to `seconds`; false if it did not (or the
// program ended without it).
bool wait_for_output(const BackgroundRun& run, const std::string& text, double seconds);
// Waits for the run to end, up to `seconds`; its exit code (128 + signal when a signal ended it,
// as a shell reports it), or -1 on time-out (the program is then killed).
int wait_exit(const BackgroundRun& run, double seconds);

}  // namespace kao::test
