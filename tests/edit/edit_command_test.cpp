// `kao edit` on the command line: bad input is one message and exit 2; --port 0 prints the
// address it serves (with the session's token), and SIGTERM stops it cleanly.
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <httplib.h>
#include <csignal>
#include <filesystem>
#include <regex>

namespace kao {
namespace {

namespace fs = std::filesystem;

const fs::path kLee = fs::path(KAO_SOURCE_DIR) / "scenes/faces/lee";

TEST(EditCommand, MissingFileWithoutPhotosIsExit2) {
    const test::ScratchDir dir("edit_cli_missing");
    const test::ToolRun r = test::run_tool(KAO_BINARY, "edit " + (dir / "nothing.json").string() + " --port 0", dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("nothing.json: no such face file: give --front IMG and --side IMG to create it"), std::string::npos) << r.err;
}

TEST(EditCommand, PhotosForAnExistingFileIsExit2) {
    const test::ScratchDir dir("edit_cli_exists");
    fs::copy_file(kLee / "face.json", dir / "face.json");
    const test::ToolRun r = test::run_tool(
        KAO_BINARY, "edit " + (dir / "face.json").string() + " --front " + (kLee / "front.png").string() + " --side " + (kLee / "side.png").string(), dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("exists already"), std::string::npos) << r.err;
}

TEST(EditCommand, UnreadablePhotoIsExit2NamingIt) {
    const test::ScratchDir dir("edit_cli_photo");
    const test::ToolRun r = test::run_tool(KAO_BINARY,
                                           "edit " + (dir / "face.json").string() + " --front " + (dir / "none.png").string() +
                                               " --side " + (kLee / "side.png").string() + " --port 0",
                                           dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("none.png"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "face.json"));
}

TEST(EditCommand, CreatesServesAndStopsOnSigterm) {
    const test::ScratchDir dir("edit_cli_serve");
    const test::BackgroundRun run = test::start_tool(
        KAO_BINARY, "edit " + (dir / "face.json").string() + " --port 0 --front " + (kLee / "front.png").string() + " --side " + (kLee / "side.png").string(), dir);
    ASSERT_TRUE(test::wait_for_output(run, " (Ctrl-C stops)", 60)) << test::slurp(run.err);
    EXPECT_TRUE(fs::exists(dir / "face.json"));
    std::smatch m;
    const std::string out = test::slurp(run.out);
    // The printed address carries the session's token; the API answers only with it.
    ASSERT_TRUE(std::regex_search(out, m, std::regex("http://127\\.0\\.0\\.1:([0-9]+)/\\?token=([0-9a-f]{48}) "))) << out;
    httplib::Client client("127.0.0.1", std::stoi(m[1]));
    EXPECT_EQ(client.Get("/api/state")->status, 403);
    EXPECT_EQ(client.Get("/?token=" + m[2].str())->status, 200);
    client.set_default_headers({{"X-Kao-Token", m[2].str()}});
    auto state = client.Get("/api/state");
    ASSERT_TRUE(state);
    EXPECT_EQ(state->status, 200);
    EXPECT_NE(state->body.find("\"to_place\""), std::string::npos);
    ::kill(run.pid, SIGTERM);
    EXPECT_EQ(test::wait_exit(run, 30), 0) << test::slurp(run.err);
    EXPECT_NE(test::slurp(run.out).find("kao edit: stopped"), std::string::npos);
}

}  // namespace
}  // namespace kao
