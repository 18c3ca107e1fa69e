// The animation part of a shot's face [S5.3]: reading `expressions` (the library folder),
// `keys`, `speech`, `gaze` and `take` (io/shot_take) from the face's entry in the shot file.
// Every mistake is an InputError naming the shot file and the JSON pointer: keys out of order, a
// weight that is not a number, an expression the folder does not have, a viseme not in the table.
//
//   "faces": [{"id": "lee", "face": "...", "expressions": "../expressions",
//              "keys": [{"frame": 1, "weights": {"smile": 0}, "interpolation": "smooth"}, ...],
//              "speech": [{"frame": 12, "viseme": "a"}, ...],
//              "gaze": [{"frame": 1, "target": "camera"}, {"frame": 40, "target": [x, y, z]}],
//              "take": {"file": "take.csv", "fps": 60}}]
#pragma once
#include "io/json_document.h"
#include "scene/face_animation.h"
#include "scene/shot.h"
#include <filesystem>
#include <memory>

namespace kao {

// Null when the entry has none of keys, speech, gaze and take. `shot` has its path, rate,
// frames, render settings and timecode read (a take is placed on them).
std::shared_ptr<const FaceAnimation> read_face_animation(const JsonField& face, const Shot& shot);

// The expression `name` from the library folder into `animation`, once; a missing folder or
// file fails at `at`, naming the file.
void need_expression(FaceAnimation& animation, const std::string& name, const std::filesystem::path& folder,
                     const JsonField& at);

}  // namespace kao
