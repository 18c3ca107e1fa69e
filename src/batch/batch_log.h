// Batch log: what a batch says as it goes, for a person and a farm manager alike. Every event is
// one text line on the log stream (`FRAME 12 DONE 4.31s PATH`, `FRAME 13 SKIPPED complete PATH`,
// `FRAME 14 FAILED why`, `PROGRESS 45% ETA 0:03:12`, `SUMMARY done 9 skipped 2 failed 1 ...`)
// and, with --log-json FILE, the same event as one JSON object per line, flushed as it happens.
// A warning (base/warnings) is a JSON event only: its text line is already on stderr.
// The JSON field names are a contract other tools read (docs/ARCHITECTURE.md, "Batch log").
#pragma once
#include "base/warnings.h"
#include <fstream>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace kao {

// A rendered frame's time, split so the batch machinery's share can be measured (tools/bench).
struct FrameSeconds {
    double total = 0;   // check + render + write: the frame's own work (its write overlaps the next render)
    double check = 0;   // --resume's check of an existing file
    double render = 0;  // FrameRenderer: evaluate, tessellate, BVH, trace
    double write = 0;   // EXR (and preview) to a temporary file, fsync, rename
};

struct BatchTotals {
    int done = 0, skipped = 0;
    std::vector<int> failed;
    double wall_seconds = 0;
    int stopped_by = 0;  // the signal that stopped the batch, 0 if none
};

class BatchLog {
public:
    // `text`: the log stream (stdout); `json_path`: "" for none, else created (InputError naming it
    // if it cannot be).
    BatchLog(std::ostream& text, const std::string& json_path);

    void started(size_t frames, int threads, double startup_seconds, const std::string& shot);
    void frame_done(int frame, const std::string& path, const FrameSeconds& s, double rss_mb, double peak_rss_mb);
    void frame_skipped(int frame, const std::string& path, double check_seconds);
    void frame_redone(int frame, const std::string& path, const std::string& problem);
    void frame_failed(int frame, const std::string& message);
    void progress(size_t finished, size_t total, double eta_seconds);
    void stopped(int signal);
    void summary(const BatchTotals& t);
    // `time`: when it was said (UTC, ISO 8601), "" for now.
    void warning(const Warning& w, const std::string& time = "");

private:
    template <class Json> void json(const Json& j);
    std::ostream& text_;
    std::unique_ptr<std::ofstream> json_;
    std::mutex json_mutex_;  // warnings come from any thread
};

// A render's warnings as its log's events, for as long as it lives: those said before the log
// is attached (while the shot loads) are kept, with their times, and logged when it is.
class WarningsToLog {
public:
    WarningsToLog();
    void attach(BatchLog& log);  // the log must outlive this object

private:
    std::mutex mutex_;
    BatchLog* log_ = nullptr;
    std::vector<std::pair<Warning, std::string>> early_;  // with their times
    WarningListener listener_;
};

// The time now, UTC, ISO 8601 with milliseconds: "2026-12-25T08:30:01.123Z".
std::string utc_time_text();

// "0:03:12" for a duration in seconds.
std::string clock_text(double seconds);

}  // namespace kao
