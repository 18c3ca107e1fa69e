// The process's warning listener, behind one mutex so warnings from worker threads stay whole.
#include "base/warnings.h"
#include <iostream>
#include <mutex>

namespace kao {

namespace {

std::mutex g_mutex;
std::function<void(const Warning&)> g_listener;
thread_local std::string t_face;

}  // namespace

std::string Warning::text() const {
    std::string s = file;
    if (!where.empty()) s += (s.empty() ? "" : ": ") + where;
    return s + (s.empty() ? "" : ": ") + message;
}

void warn(const Warning& warning) {
    Warning w = warning;
    if (w.face.empty()) w.face = t_face;
    const std::lock_guard<std::mutex> lock(g_mutex);
    std::cerr << "kao: warning: " << w.text() << std::endl;
    if (g_listener) g_listener(w);
}

WarningListener::WarningListener(std::function<void(const Warning&)> listener) {
    const std::lock_guard<std::mutex> lock(g_mutex);
    previous_ = std::move(g_listener);
    g_listener = std::move(listener);
}

WarningListener::~WarningListener() {
    const std::lock_guard<std::mutex> lock(g_mutex);
    g_listener = std::move(previous_);
}

WarningFaceScope::WarningFaceScope(std::string face) : previous_(std::move(t_face)) { t_face = std::move(face); }

WarningFaceScope::~WarningFaceScope() { t_face = std::move(previous_); }

}  // namespace kao
