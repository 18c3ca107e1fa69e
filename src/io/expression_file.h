// Expression files (scenes/expressions/*.json) and posed-target files (the input of
// `kao expression encode`): reading with one clear message per mistake (file, JSON pointer, what
// was expected), and writing. Angles beyond what a face can do are warnings naming the limit.
//
// Expression file:
//   {"kao_expression": 1, "name": "smile", "length_scale": "face_width",
//    "angles": {"jaw_deg": 0, "upper_lid_deg": [l, r], "lower_lid_deg": [l, r],
//               "eye_yaw_deg": [l, r], "eye_pitch_deg": [l, r]},          all optional
//    "points": {"ch_l": {"alpha": a, "beta": b, "gamma": c, "derivatives": ["forward", "backward"]}},
//    "controls": [[i, j, alpha, beta, gamma], ...]}                                 optional
//    (a control may also be the object {"control": [i, j], "alpha": a, "beta": b, "gamma": c})
// Posed file: {"kao_posed": 1, "name"?: "smile", "angles"?: {...}, "points": {"ch_l": [x, y, z]},
//              "controls"?: [{"control": [i, j], "position": [x, y, z]}]}
#pragma once
#include "expression/expression.h"
#include <nlohmann/json.hpp>
#include <map>
#include <string>
#include <vector>

namespace kao {

struct PosedTargets {
    std::string name;
    FacePose pose;
    std::map<std::string, Vec3d> points;
    std::map<std::pair<int, int>, Vec3d> controls;  // fine-grid control points' target positions
};

// `warnings` collects angles beyond their physiological limits (the file still loads).
Expression load_expression_file(const std::string& path, std::vector<std::string>* warnings = nullptr);
PosedTargets load_posed_file(const std::string& path, std::vector<std::string>* warnings = nullptr);
// Every expression file (*.json) directly in an expression library folder, by file name without
// ".json" (the name a shot's keys use); an InputError naming the folder if it is not one.
std::map<std::string, Expression> load_expression_folder(const std::string& folder,
                                                         std::vector<std::string>* warnings = nullptr);
// The expression file's JSON (written by the caller, atomically: batch/ is above io/).
nlohmann::json expression_json(const Expression& e);

}  // namespace kao
