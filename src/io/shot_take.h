// A shot face's capture take (the entry's "take" object): which file, at what rate, how it
// meets the shot's frames, and which of the face's expressions its curves drive.
//
//   "take": {"file": "take.csv", "fps": 60, "hold": false}       a Live Link Face CSV
//   "take": {"gltf": "take.glb", "animation": 0, "hold": false}  a glTF animation of weights
//
// A CSV take is matched by SMPTE timecode: shot frame f is at the shot's `timecode` (required)
// plus (f - first frame) / the shot's fps; its own timecodes count at `fps` (default the shot's).
// A glTF take's times are seconds from the shot's first frame. The take must cover every frame
// and the shutter's span around it, else `hold: true` holds its first and last sample. Each
// curve drives the expression arkit/<name> of the face's `expressions` folder (tongueOut, which
// kao has no shape for, none). Mistakes are InputErrors at the take's pointer; the file's own
// (line and column, JSON pointer) are in the message.
#pragma once
#include "io/json_document.h"
#include "scene/face_animation.h"
#include "scene/shot.h"
#include <filesystem>

namespace kao {

// `shot` has its path, rate, frames, render settings and timecode read; the take's expressions
// are loaded into `animation` from `expressions` (the face's folder; empty if none).
ShotTake read_shot_take(const JsonField& take, const Shot& shot, FaceAnimation& animation,
                        const std::filesystem::path& expressions);

}  // namespace kao
