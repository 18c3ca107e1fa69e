// Timecode: to and from a frame count, with the SMPTE drop-frame rule.
#include "scene/timecode.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>

namespace kao {

int nominal_fps(const FrameRate& rate) { return int(std::lround(rate.fps())); }

bool drop_frame_allowed(const FrameRate& rate) {
    return rate.denominator == 1001 && (rate.numerator == 30000 || rate.numerator == 60000);
}

namespace {

int dropped_per_minute(const FrameRate& rate) { return nominal_fps(rate) / 15; }  // 2 at 29.97, 4 at 59.94

long to_frames(const Timecode& t, const FrameRate& rate) {
    const long fps = nominal_fps(rate);
    long n = ((long(t.hours) * 60 + t.minutes) * 60 + t.seconds) * fps + t.frames;
    if (t.drop_frame) {
        const long minutes = long(t.hours) * 60 + t.minutes;
        n -= dropped_per_minute(rate) * (minutes - minutes / 10);
    }
    return n;
}

Timecode from_frames(long n, const FrameRate& rate, bool drop) {
    const long fps = nominal_fps(rate);
    if (drop) {  // put the skipped frame numbers back, then count as if none were skipped
        const long d = dropped_per_minute(rate), per_minute = fps * 60 - d, per_ten = per_minute * 10 + d;
        const long tens = n / per_ten, rest = n % per_ten;
        n += 9 * d * tens + (rest > d ? d * ((rest - d) / per_minute) : 0);
    }
    Timecode t;
    t.drop_frame = drop;
    t.frames = int(n % fps);
    t.seconds = int((n / fps) % 60);
    t.minutes = int((n / (fps * 60)) % 60);
    t.hours = int((n / (fps * 3600)) % 24);
    return t;
}

}  // namespace

long frames_since_midnight(const Timecode& t, const FrameRate& rate) { return to_frames(t, rate); }

Timecode timecode_at_frame(long n, const FrameRate& rate, bool drop) { return from_frames(n, rate, drop); }

double seconds_since_midnight(const Timecode& t, const FrameRate& rate, double subframe) {
    return rate.seconds(double(to_frames(t, rate)) + subframe);
}

std::string timecode_text_at(double seconds, const FrameRate& rate, bool drop) {
    const double frames = seconds * rate.fps();
    long whole = long(std::floor(frames + 1e-9));
    const double fraction = std::max(0.0, frames - double(whole));
    std::string text = from_frames(std::max(0L, whole), rate, drop && drop_frame_allowed(rate)).text();
    if (fraction > 5e-4) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "%.3f", std::min(fraction, 0.999));
        text += buf + 1;  // ".fff"
    }
    return text;
}

std::string Timecode::text() const {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%02d:%02d:%02d%c%02d", hours, minutes, seconds, drop_frame ? ';' : ':', frames);
    return buf;
}

Timecode timecode_after(const Timecode& start, long frames, const FrameRate& rate) {
    return from_frames(to_frames(start, rate) + frames, rate, start.drop_frame);
}

bool parse_timecode(const std::string& text, const FrameRate& rate, Timecode& out) {
    static const std::regex form("([0-9]{2}):([0-9]{2}):([0-9]{2})([:;])([0-9]{2})");
    std::smatch m;
    if (!std::regex_match(text, m, form)) return false;
    Timecode t{std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[5]), m[4] == ";"};
    if (t.hours > 23 || t.minutes > 59 || t.seconds > 59 || t.frames >= nominal_fps(rate)) return false;
    if (t.drop_frame && !drop_frame_allowed(rate)) return false;
    // A drop-frame timecode never names a skipped frame number.
    if (t.drop_frame && t.seconds == 0 && t.minutes % 10 != 0 && t.frames < dropped_per_minute(rate)) return false;
    out = t;
    return true;
}

}  // namespace kao
