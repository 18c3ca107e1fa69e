// Batch log lines and their JSON twins (nlohmann-json).
#include "batch/batch_log.h"
#include "base/error.h"
#include "batch/host_name.h"
#include <nlohmann/json.hpp>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <ostream>

namespace kao {

namespace {

std::string seconds_text(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2fs", s);
    return buf;
}

std::string signal_name(int sig) {
    switch (sig) {
        case SIGINT: return "SIGINT";
        case SIGTERM: return "SIGTERM";
        default: return "signal " + std::to_string(sig);
    }
}

// `v` to `digits` decimals, so the JSON shows 4.31, not 4.3099999999999996.
double rounded(double v, int digits) {
    const double scale = std::pow(10.0, digits);
    return std::round(v * scale) / scale;
}

}  // namespace

std::string clock_text(double seconds) {
    const long s = std::lround(std::max(0.0, seconds));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    return buf;
}

BatchLog::BatchLog(std::ostream& text, const std::string& json_path) : text_(text) {
    if (json_path.empty()) return;
    json_ = std::make_unique<std::ofstream>(json_path, std::ios::trunc);
    if (!*json_) throw InputError("--log-json", "", "cannot write the JSON log \"" + json_path + "\": " + std::strerror(errno));
}

std::string utc_time_text() {
    const auto now = std::chrono::system_clock::now();
    const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
    const long ms = long(std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000);
    std::tm utc{};
    gmtime_r(&seconds, &utc);
    char buf[96];
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03ldZ", utc.tm_year + 1900, utc.tm_mon + 1,
                  utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, ms);
    return buf;
}

template <class Json>
void BatchLog::json(const Json& j) {
    if (!json_) return;
    nlohmann::json stamped = j;
    if (!stamped.contains("time")) stamped["time"] = utc_time_text();  // a farm's logs are read across machines and days
    const std::lock_guard<std::mutex> lock(json_mutex_);
    *json_ << stamped.dump() << std::endl;  // endl: a manager tailing the file sees each line at once
}

void BatchLog::started(size_t frames, int threads, double startup_seconds, const std::string& shot) {
    const std::string host = host_name();
    text_ << "START " << frames << " frames, " << threads << " threads, startup " << seconds_text(startup_seconds) << " "
          << shot << " on " << host << " at " << utc_time_text() << std::endl;
    json(nlohmann::json{{"event", "start"}, {"shot", shot}, {"frames", frames}, {"threads", threads},
                        {"startup_seconds", rounded(startup_seconds, 4)}, {"host", host}});
}

void BatchLog::frame_done(int frame, const std::string& path, const FrameSeconds& s, double rss_mb, double peak_rss_mb) {
    text_ << "FRAME " << frame << " DONE " << seconds_text(s.total) << " " << path << std::endl;
    json(nlohmann::json{{"event", "frame"}, {"frame", frame}, {"status", "done"}, {"path", path},
                        {"seconds", rounded(s.total, 4)}, {"check_seconds", rounded(s.check, 5)},
                        {"render_seconds", rounded(s.render, 4)}, {"write_seconds", rounded(s.write, 5)},
                        {"rss_mb", rounded(rss_mb, 2)}, {"peak_rss_mb", rounded(peak_rss_mb, 2)}});
}

void BatchLog::frame_skipped(int frame, const std::string& path, double check_seconds) {
    text_ << "FRAME " << frame << " SKIPPED complete " << path << std::endl;
    json(nlohmann::json{{"event", "frame"}, {"frame", frame}, {"status", "skipped"}, {"path", path},
                        {"check_seconds", rounded(check_seconds, 5)}});
}

void BatchLog::frame_redone(int frame, const std::string& path, const std::string& problem) {
    text_ << "FRAME " << frame << " RENDERING AGAIN " << path << " " << problem << std::endl;
    json(nlohmann::json{{"event", "frame"}, {"frame", frame}, {"status", "incomplete"}, {"path", path},
                        {"problem", problem}});
}

void BatchLog::frame_failed(int frame, const std::string& message) {
    text_ << "FRAME " << frame << " FAILED " << message << std::endl;
    json(nlohmann::json{{"event", "frame"}, {"frame", frame}, {"status", "failed"}, {"message", message}});
}

void BatchLog::progress(size_t finished, size_t total, double eta_seconds) {
    const int percent = total ? int(100 * finished / total) : 100;
    text_ << "PROGRESS " << percent << "% ETA " << clock_text(eta_seconds) << std::endl;
    json(nlohmann::json{{"event", "progress"}, {"percent", percent}, {"finished", finished}, {"total", total},
                        {"eta_seconds", rounded(eta_seconds, 1)}});
}

void BatchLog::stopped(int signal) {
    text_ << "STOPPED by " << signal_name(signal) << ": the frame in progress was abandoned, finished frames kept"
          << std::endl;
    json(nlohmann::json{{"event", "stopped"}, {"signal", signal}, {"signal_name", signal_name(signal)}});
}

void BatchLog::summary(const BatchTotals& t) {
    text_ << "SUMMARY done " << t.done << " skipped " << t.skipped << " failed " << t.failed.size() << " wall "
          << seconds_text(t.wall_seconds);
    if (!t.failed.empty()) {
        text_ << " failed frames:";
        for (int f : t.failed) text_ << " " << f;
    }
    text_ << " at " << utc_time_text() << std::endl;
    json(nlohmann::json{{"event", "summary"}, {"done", t.done}, {"skipped", t.skipped}, {"failed", t.failed},
                        {"wall_seconds", rounded(t.wall_seconds, 3)}, {"stopped_by", t.stopped_by}});
}

void BatchLog::warning(const Warning& w, const std::string& time) {
    nlohmann::json j{{"event", "warning"}, {"message", w.text()}};
    if (!w.file.empty()) j["file"] = w.file;
    if (!w.where.empty()) j["where"] = w.where;
    if (!w.face.empty()) j["face"] = w.face;
    if (w.frame) j["frame"] = *w.frame;
    if (!time.empty()) j["time"] = time;
    json(j);
}

WarningsToLog::WarningsToLog()
    : listener_([this](const Warning& w) {
          const std::lock_guard<std::mutex> lock(mutex_);
          if (log_) log_->warning(w);
          else early_.emplace_back(w, utc_time_text());
      }) {}

void WarningsToLog::attach(BatchLog& log) {
    const std::lock_guard<std::mutex> lock(mutex_);
    log_ = &log;
    for (const auto& [w, time] : early_) log.warning(w, time);
    early_.clear();
}

}  // namespace kao
