// Atomic frame output [issue 6]: a failed write leaves the final path as it was and no temporary
// file; leftovers of dead writers on this host are removed, a live writer's are not; an output
// folder that cannot be made or written is an InputError before anything renders.
#include "batch/atomic_output.h"
#include "base/error.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace kao {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

size_t files_in(const fs::path& folder) {
    size_t n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(folder)) ++n;
    return n;
}

std::string host() {
    char buf[256] = {};
    ::gethostname(buf, sizeof buf - 1);
    return buf;
}

// A pid that was a process of this host and is no longer one.
pid_t dead_pid() {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    return child;
}

TEST(AtomicOutput, AFinishedWriteIsAtTheFinalPathAndNothingElseIs) {
    const fs::path folder = kao::test::fresh_folder("atomic_output_ok");
    const std::string target = (folder / "f.exr").string();
    write_atomically(target, [](const std::string& temp) {
        EXPECT_NE(temp, "");
        std::ofstream(temp) << "frame";
    });
    EXPECT_EQ(read(target), "frame");
    EXPECT_EQ(files_in(folder), 1u);
}

TEST(AtomicOutput, AFailedWriteLeavesTheEarlierFrameAndNoTemporaryFile) {
    const fs::path folder = kao::test::fresh_folder("atomic_output_fail");
    const std::string target = (folder / "f.exr").string();
    std::ofstream(target) << "earlier";
    EXPECT_THROW(write_atomically(target,
                                  [](const std::string& temp) {
                                      std::ofstream(temp) << "half a fr";
                                      throw RenderError("disk full");
                                  }),
                 RenderError);
    EXPECT_EQ(read(target), "earlier");
    EXPECT_EQ(files_in(folder), 1u);
}

TEST(AtomicOutput, StaleTemporaryFilesOfDeadWritersGoLiveOnesStay) {
    const fs::path folder = kao::test::fresh_folder("atomic_output_stale");
    const std::string target = (folder / "f.0007.exr").string();
    const fs::path dead = folder / (".f.0007.exr.tmp-" + host() + "-" + std::to_string(dead_pid()));
    const fs::path live = folder / (".f.0007.exr.tmp-" + host() + "-" + std::to_string(::getppid()));
    const fs::path other_host = folder / ".f.0007.exr.tmp-elsewhere-1";
    const fs::path other_frame = folder / (".f.0008.exr.tmp-" + host() + "-" + std::to_string(dead_pid()));
    for (const fs::path& p : {dead, live, other_host, other_frame}) std::ofstream(p) << "x";
    EXPECT_EQ(remove_stale_temp_files(target), 1);
    EXPECT_FALSE(fs::exists(dead));
    EXPECT_TRUE(fs::exists(live));
    EXPECT_TRUE(fs::exists(other_host));
    EXPECT_TRUE(fs::exists(other_frame));
}

TEST(AtomicOutput, AnOutputFolderThatCannotBeMadeIsAnInputErrorNamingIt) {
    const fs::path folder = kao::test::fresh_folder("atomic_output_blocked");
    std::ofstream(folder / "file") << "in the way";
    const std::string target = (folder / "file" / "frames" / "f.0001.exr").string();
    try {
        check_output_folder(target);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find((folder / "file" / "frames").string()), std::string::npos) << e.what();
    }
    check_output_folder((folder / "new" / "f.0001.exr").string());
    EXPECT_TRUE(fs::is_directory(folder / "new"));
    EXPECT_EQ(files_in(folder / "new"), 0u);  // the probe file is gone
}

}  // namespace
}  // namespace kao
