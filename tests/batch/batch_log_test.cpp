// The batch log [issue 6]: the text lines a farm manager parses and their JSON-lines twins, whose
// field names are a contract (docs/ARCHITECTURE.md, "Batch log").
#include "batch/batch_log.h"
#include "base/error.h"
#include <nlohmann/json.hpp>
#include <gtest/gtest.h>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

namespace kao {
namespace {

namespace fs = std::filesystem;

std::vector<nlohmann::json> json_lines(const fs::path& p) {
    std::ifstream f(p);
    std::vector<nlohmann::json> lines;
    for (std::string line; std::getline(f, line);) lines.push_back(nlohmann::json::parse(line));
    return lines;
}

TEST(BatchLog, TextLinesAndJsonLinesSayTheSameEvents) {
    const fs::path json = fs::path(::testing::TempDir()) / "kao_batch_log.jsonl";
    std::ostringstream text;
    {
        BatchLog log(text, json.string());
        log.started(3, 2, 0.5, "shot.json");
        FrameSeconds s;
        s.total = 4.3101;
        s.render = 4.2;
        s.write = 0.1;
        log.frame_done(12, "out/f.0012.exr", s, 500.5, 512.25);
        log.frame_skipped(13, "out/f.0013.exr", 0.002);
        log.frame_failed(14, "out/f.0014.exr: File too large");
        log.progress(2, 3, 192.4);
        log.stopped(SIGTERM);
        BatchTotals t;
        t.done = 1;
        t.skipped = 1;
        t.failed = {14};
        t.wall_seconds = 9.5;
        t.stopped_by = SIGTERM;
        log.summary(t);
    }
    const std::string out = text.str();
    EXPECT_NE(out.find("FRAME 12 DONE 4.31s out/f.0012.exr\n"), std::string::npos) << out;
    EXPECT_NE(out.find("FRAME 13 SKIPPED complete out/f.0013.exr\n"), std::string::npos) << out;
    EXPECT_NE(out.find("FRAME 14 FAILED out/f.0014.exr: File too large\n"), std::string::npos) << out;
    EXPECT_NE(out.find("PROGRESS 66% ETA 0:03:12\n"), std::string::npos) << out;
    EXPECT_NE(out.find("STOPPED by SIGTERM"), std::string::npos) << out;
    EXPECT_NE(out.find("SUMMARY done 1 skipped 1 failed 1 wall 9.50s failed frames: 14 at "), std::string::npos) << out;

    const std::vector<nlohmann::json> j = json_lines(json);
    ASSERT_EQ(j.size(), 7u);
    EXPECT_EQ(j[0]["event"], "start");
    EXPECT_EQ(j[0]["frames"], 3);
    EXPECT_EQ(j[0]["threads"], 2);
    EXPECT_EQ(j[1]["event"], "frame");
    EXPECT_EQ(j[1]["frame"], 12);
    EXPECT_EQ(j[1]["status"], "done");
    EXPECT_EQ(j[1]["path"], "out/f.0012.exr");
    EXPECT_DOUBLE_EQ(j[1]["seconds"].get<double>(), 4.3101);
    EXPECT_DOUBLE_EQ(j[1]["render_seconds"].get<double>(), 4.2);
    EXPECT_DOUBLE_EQ(j[1]["write_seconds"].get<double>(), 0.1);
    EXPECT_DOUBLE_EQ(j[1]["rss_mb"].get<double>(), 500.5);
    EXPECT_DOUBLE_EQ(j[1]["peak_rss_mb"].get<double>(), 512.25);
    EXPECT_EQ(j[2]["status"], "skipped");
    EXPECT_EQ(j[3]["status"], "failed");
    EXPECT_EQ(j[3]["message"], "out/f.0014.exr: File too large");
    EXPECT_EQ(j[4]["event"], "progress");
    EXPECT_EQ(j[4]["percent"], 66);
    EXPECT_DOUBLE_EQ(j[4]["eta_seconds"].get<double>(), 192.4);
    EXPECT_EQ(j[5]["event"], "stopped");
    EXPECT_EQ(j[5]["signal"], SIGTERM);
    EXPECT_EQ(j[6]["event"], "summary");
    EXPECT_EQ(j[6]["failed"], nlohmann::json::array({14}));
    EXPECT_EQ(j[6]["stopped_by"], SIGTERM);
    // A farm's logs are read across machines and days: the start names its host, and every
    // event carries its UTC time (ISO 8601, milliseconds), in order.
    EXPECT_FALSE(j[0]["host"].get<std::string>().empty());
    EXPECT_NE(out.find("shot.json on " + j[0]["host"].get<std::string>() + " at 20"), std::string::npos) << out;
    std::string previous;
    for (const nlohmann::json& e : j) {
        const std::string time = e.at("time").get<std::string>();
        ASSERT_EQ(time.size(), 24u) << time;
        EXPECT_EQ(time[10], 'T') << time;
        EXPECT_EQ(time.back(), 'Z') << time;
        EXPECT_GE(time, previous);
        previous = time;
    }
    EXPECT_NE(out.find("failed frames: 14 at 20"), std::string::npos) << out;
}

TEST(BatchLog, WarningsAreJsonEventsAndThoseBeforeTheLogKeepTheirTime) {
    const fs::path json = fs::path(::testing::TempDir()) / "kao_batch_log_warnings.jsonl";
    std::ostringstream text;
    {
        std::optional<BatchLog> log;
        WarningsToLog warnings;
        warn({"face.json", "/points/en_r", "3.2 cm from the fitted head", "lee"});  // the shot loading
        const std::string before_log = utc_time_text();
        log.emplace(text, json.string());
        log->started(1, 1, 0.1, "shot.json");
        warnings.attach(*log);
        Warning w{"", "", "a frame's doubt"};
        w.frame = 7;
        warn(w);
        EXPECT_LE(json_lines(json).at(1).at("time").get<std::string>(), before_log);
    }
    warn({"after.json", "", "no log listens any more"});
    EXPECT_EQ(text.str().find("warning"), std::string::npos) << "a warning has no text line (stderr has it): " << text.str();
    const std::vector<nlohmann::json> j = json_lines(json);
    ASSERT_EQ(j.size(), 3u);
    EXPECT_EQ(j[0]["event"], "start");
    EXPECT_EQ(j[1]["event"], "warning");
    EXPECT_EQ(j[1]["message"], "face.json: /points/en_r: 3.2 cm from the fitted head");
    EXPECT_EQ(j[1]["file"], "face.json");
    EXPECT_EQ(j[1]["where"], "/points/en_r");
    EXPECT_EQ(j[1]["face"], "lee");
    EXPECT_FALSE(j[1].contains("frame"));
    EXPECT_EQ(j[2]["event"], "warning");
    EXPECT_EQ(j[2]["message"], "a frame's doubt");
    EXPECT_EQ(j[2]["frame"], 7);
    EXPECT_FALSE(j[2].contains("file"));
    EXPECT_FALSE(j[2].contains("face"));
    EXPECT_EQ(j[2].at("time").get<std::string>().size(), 24u);
}

TEST(BatchLog, AJsonLogThatCannotBeCreatedIsAnInputError) {
    std::ostringstream text;
    EXPECT_THROW(BatchLog(text, "/nonexistent-folder/kao/log.jsonl"), InputError);
}

TEST(BatchLog, ClockTextIsHoursMinutesSeconds) {
    EXPECT_EQ(clock_text(0), "0:00:00");
    EXPECT_EQ(clock_text(59.6), "0:01:00");
    EXPECT_EQ(clock_text(3 * 3600 + 7 * 60 + 5), "3:07:05");
    EXPECT_EQ(clock_text(-2), "0:00:00");
}

}  // namespace
}  // namespace kao
