// Timecode: SMPTE hours:minutes:seconds:frames for a shot's frames (the EXR `timeCode`), with
// drop-frame counting at 29.97 and 59.94 fps (frame numbers 0-1, or 0-3, skipped at the start of
// every minute but each tenth), so the timecode keeps to the wall clock.
#pragma once
#include "scene/frame_rate.h"
#include <string>

namespace kao {

struct Timecode {
    int hours = 0, minutes = 0, seconds = 0, frames = 0;
    bool drop_frame = false;
    std::string text() const;  // "01:00:00:00", or "00:10:00;00" when drop-frame
};

// The nominal (integer) frame rate of timecode at `rate` (30 for 29.97), and whether drop-frame
// counting exists there.
int nominal_fps(const FrameRate& rate);
bool drop_frame_allowed(const FrameRate& rate);

// The timecode `frames` frames after `start` (frames >= 0), counted at `rate`.
Timecode timecode_after(const Timecode& start, long frames, const FrameRate& rate);
// "HH:MM:SS:FF" (';' before the frames for drop-frame); false when the text is not a timecode of
// that rate.
bool parse_timecode(const std::string& text, const FrameRate& rate, Timecode& out);

}  // namespace kao
