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

// Frames since midnight that a timecode names at `rate` (drop-frame numbers counted out), and
// the timecode of such a count (drop-frame when `drop`; counts past a day wrap).
long frames_since_midnight(const Timecode& t, const FrameRate& rate);
Timecode timecode_at_frame(long frames_since_midnight, const FrameRate& rate, bool drop);
// Seconds since midnight of a timecode plus `subframe` (0..1) of a frame, at `rate`; and that
// time as text, "HH:MM:SS:FF" with ".fff" when it falls between frames (how a capture take
// writes its timecodes).
double seconds_since_midnight(const Timecode& t, const FrameRate& rate, double subframe = 0);
std::string timecode_text_at(double seconds, const FrameRate& rate, bool drop);

}  // namespace kao
