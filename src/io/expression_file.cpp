// Expression and posed-target files through JsonDocument; written atomically.
#include "io/expression_file.h"
#include "face/face_layout.h"
#include "face/landmarks.h"
#include "io/json_document.h"
#include "base/error.h"
#include <cmath>
#include <filesystem>

namespace kao {

namespace {

// A landmark name key: known, and one that expressions move [S2.4].
std::string moving_landmark(const JsonField& f, const std::string& key) {
    const auto l = find_landmark(key);
    if (!l) {
        std::vector<std::string> names;
        for (const Landmark& m : landmark_table()) names.push_back(m.name);
        const std::string near = closest_name(key, names);
        f.fail("unknown feature point \"" + key + "\"" + (near.empty() ? std::string() : " (did you mean \"" + near + "\"?)"));
    }
    if (!l->has(kMoving))
        f.fail("feature point \"" + key + "\" does not move in expressions (S2.4: it is not a moving point)");
    return key;
}

struct AngleLimit {
    const char* key;
    double lo, hi;
};
// Physiological limits (degrees): beyond them a warning, not an error (stylised characters).
constexpr AngleLimit kLimits[] = {{"jaw_deg", -5, 35},       {"upper_lid_deg", -60, 45}, {"lower_lid_deg", -20, 30},
                                  {"eye_yaw_deg", -45, 45},  {"eye_pitch_deg", -35, 35}};

void check_limit(const JsonField& f, const AngleLimit& lim, double v, std::vector<std::string>* warnings) {
    if (warnings && (v < lim.lo || v > lim.hi))
        warnings->push_back(f.pointer() + ": " + std::to_string(v) + " degrees is beyond the physiological range " +
                            std::to_string(int(lim.lo)) + " to " + std::to_string(int(lim.hi)));
}

void read_pair(const JsonField& f, const AngleLimit& lim, double out[2], std::vector<std::string>* warnings) {
    f.expect_array("[left, right] in degrees", 2);
    for (size_t k = 0; k < 2; ++k) {
        out[k] = f.at(k).number("an angle in degrees");
        check_limit(f.at(k), lim, out[k], warnings);
    }
}

FacePose read_angles(const JsonField& root, std::vector<std::string>* warnings) {
    FacePose p;
    if (!root.has("angles")) return p;
    const JsonField a = root.at("angles");
    a.expect_object({"jaw_deg", "upper_lid_deg", "lower_lid_deg", "eye_yaw_deg", "eye_pitch_deg"}, "the angles");
    if (a.has("jaw_deg")) {
        p.jaw_deg = a.at("jaw_deg").number("an angle in degrees");
        check_limit(a.at("jaw_deg"), kLimits[0], p.jaw_deg, warnings);
    }
    double* pairs[] = {p.upper_lid_deg, p.lower_lid_deg, p.eye_yaw_deg, p.eye_pitch_deg};
    for (int k = 1; k < 5; ++k)
        if (a.has(kLimits[k].key)) read_pair(a.at(kLimits[k].key), kLimits[k], pairs[k - 1], warnings);
    return p;
}

nlohmann::json angles_json(const FacePose& p) {
    return {{"jaw_deg", p.jaw_deg},
            {"upper_lid_deg", {p.upper_lid_deg[0], p.upper_lid_deg[1]}},
            {"lower_lid_deg", {p.lower_lid_deg[0], p.lower_lid_deg[1]}},
            {"eye_yaw_deg", {p.eye_yaw_deg[0], p.eye_yaw_deg[1]}},
            {"eye_pitch_deg", {p.eye_pitch_deg[0], p.eye_pitch_deg[1]}}};
}

// A control point index [i, j] on the fine grid (the same grid on every face): i a column, j a row
// below the crown's pole row 0.
std::pair<int, int> fine_control(const JsonField& i, const JsonField& j) {
    static const SplineSurface grid = fine_grid();  // the layout's, fixed: made once
    const int nu = grid.nu(), nw = grid.nw();
    return std::make_pair(i.integer_in(0, nu - 1, "a column i in 0.." + std::to_string(nu - 1) + " of the fine grid"),
                          j.integer_in(1, nw - 1, "a row j in 1.." + std::to_string(nw - 1) +
                                                      " of the fine grid (row 0 is the crown's pole)"));
}

// A list of {control: [i, j], ...}: `read(ij, item)` for each.
template <class Read>
void read_controls(const JsonField& root, const std::string& what, std::initializer_list<const char*> known, const Read& read) {
    if (!root.has("controls")) return;
    const JsonField list = root.at("controls");
    const size_t n = list.expect_array("a list of " + what);
    for (size_t k = 0; k < n; ++k) {
        const JsonField item = list.at(k);
        item.expect_object(known, what);
        const JsonField c = item.required("control", "the fine control point [i, j]");
        c.expect_array("a control point index [i, j]", 2);
        read(fine_control(c.at(size_t(0)), c.at(size_t(1))), item);
    }
}

// An expression's encoded control points: rows [i, j, alpha, beta, gamma] (what kao writes: the
// ARKit library moves thousands each), or objects {control: [i, j], alpha, beta, gamma}.
void read_encoded_controls(const JsonField& root, Expression& e) {
    if (!root.has("controls")) return;
    const JsonField list = root.at("controls");
    const size_t n = list.expect_array("a list of encoded control points [i, j, alpha, beta, gamma]");
    const auto index = fine_control;
    for (size_t k = 0; k < n; ++k) {
        const JsonField item = list.at(k);
        if (item.value().is_array()) {
            item.expect_array("an encoded control point [i, j, alpha, beta, gamma]", 5);
            e.controls[index(item.at(size_t(0)), item.at(size_t(1)))] =
                Vec3d(item.at(size_t(2)).number("alpha, a number"), item.at(size_t(3)).number("beta, a number"),
                      item.at(size_t(4)).number("gamma, a number"));
            continue;
        }
        item.expect_object({"control", "alpha", "beta", "gamma"},
                           "an encoded control point [i, j, alpha, beta, gamma] or {control, alpha, beta, gamma}");
        const JsonField c = item.required("control", "the fine control point [i, j]");
        c.expect_array("a control point index [i, j]", 2);
        e.controls[index(c.at(size_t(0)), c.at(size_t(1)))] =
            Vec3d(item.required("alpha", "alpha").number("a number"), item.required("beta", "beta").number("a number"),
                  item.required("gamma", "gamma").number("a number"));
    }
}

// A mixed expression {"kao_expression": 1, "name", "mix": {"arkit/mouthSmileLeft": 1, ...}}: the
// weighted sum of other expression files, named by path relative to this one without ".json".
Expression load_mixed(const std::string& path, const JsonField& root, std::vector<std::string>* warnings);

bool read_direction(const JsonField& f) {
    const std::string v = f.string("\"forward\" or \"backward\"");
    if (v != "forward" && v != "backward") f.expected("\"forward\" or \"backward\"");
    return v == "forward";
}

}  // namespace

Expression load_expression_file(const std::string& path, std::vector<std::string>* warnings) {
    const JsonDocument doc = load_json_file(path, "expression file");
    const JsonField root = doc.root();
    root.expect_object({"kao_expression", "name", "length_scale", "angles", "points", "controls", "mix"}, "an expression file object");
    if (root.required("kao_expression", "the expression file version").integer("version 1") != 1)
        root.at("kao_expression").expected("version 1");
    if (root.has("length_scale") && root.at("length_scale").string("\"face_width\"") != "face_width")
        root.at("length_scale").expected("\"face_width\" (gamma is a normal displacement over the face width)");
    if (root.has("mix")) return load_mixed(path, root, warnings);
    Expression e;
    e.name = root.required("name", "the expression's name").string("a name");
    e.pose = read_angles(root, warnings);
    read_encoded_controls(root, e);
    if (!root.has("points")) return e;
    const JsonField points = root.at("points");
    if (!points.value().is_object()) points.expected("an object of feature point names");
    for (const auto& item : points.value().items()) {
        const JsonField p = points.at(item.key());
        const std::string name = moving_landmark(p, item.key());
        p.expect_object({"alpha", "beta", "gamma", "derivatives"}, "an encoded displacement {alpha, beta, gamma, derivatives}");
        EncodedDisplacement d;
        d.abc = Vec3d(p.required("alpha", "alpha").number("a number"), p.required("beta", "beta").number("a number"),
                      p.required("gamma", "gamma").number("a number"));
        if (p.has("derivatives")) {
            const JsonField dir = p.at("derivatives");
            dir.expect_array("[u, w] derivative sides", 2);
            d.forward_u = read_direction(dir.at(size_t(0)));
            d.forward_w = read_direction(dir.at(size_t(1)));
        }
        e.points[name] = d;
    }
    return e;
}

PosedTargets load_posed_file(const std::string& path, std::vector<std::string>* warnings) {
    const JsonDocument doc = load_json_file(path, "posed file");
    const JsonField root = doc.root();
    root.expect_object({"kao_posed", "name", "angles", "points", "controls"}, "a posed file object");
    if (root.required("kao_posed", "the posed file version").integer("version 1") != 1) root.at("kao_posed").expected("version 1");
    PosedTargets t;
    if (root.has("name")) t.name = root.at("name").string("a name");
    t.pose = read_angles(root, warnings);
    read_controls(root, "control point targets {control, position}", {"control", "position"},
                  [&](std::pair<int, int> ij, const JsonField& item) {
                      t.controls[ij] = item.required("position", "the target [x, y, z]").vec3("a position [x, y, z]");
                  });
    if (!root.has("points")) return t;
    const JsonField points = root.at("points");
    if (!points.value().is_object()) points.expected("an object of feature point names to [x, y, z]");
    for (const auto& item : points.value().items()) {
        const JsonField p = points.at(item.key());
        t.points[moving_landmark(p, item.key())] = p.vec3("a position [x, y, z] in the face's frame");
    }
    return t;
}

namespace {

Expression load_mixed(const std::string& path, const JsonField& root, std::vector<std::string>* warnings) {
    root.expect_object({"kao_expression", "name", "mix"}, "a mixed expression {kao_expression, name, mix}");
    const std::string name = root.required("name", "the expression's name").string("a name");
    const JsonField mix = root.at("mix");
    if (!mix.value().is_object() || mix.value().empty()) mix.expected("an object of expression files and weights");
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    std::vector<Expression> parts;
    std::vector<double> weights;
    for (const auto& item : mix.value().items()) {
        const JsonField w = mix.at(item.key());
        weights.push_back(w.number("a weight"));
        const std::filesystem::path part = dir / (item.key() + ".json");
        if (!std::filesystem::is_regular_file(part)) w.fail("no expression file " + part.string());
        if (load_json_file(part.string(), "expression file").root().has("mix"))
            w.fail(part.string() + " is a mixed expression itself (a mix names plain expression files)");
        parts.push_back(load_expression_file(part.string(), warnings));
    }
    std::vector<WeightedExpression> blend;
    for (size_t k = 0; k < parts.size(); ++k) blend.push_back({&parts[k], weights[k]});
    return mixed_expression(name, blend);
}

}  // namespace

nlohmann::json expression_json(const Expression& e) {
    nlohmann::json points = nlohmann::json::object();
    for (const auto& [name, d] : e.points)
        points[name] = {{"alpha", d.abc.x}, {"beta", d.abc.y}, {"gamma", d.abc.z},
                        {"derivatives", {d.forward_u ? "forward" : "backward", d.forward_w ? "forward" : "backward"}}};
    nlohmann::json j = {{"kao_expression", 1}, {"name", e.name}, {"length_scale", "face_width"},
                        {"angles", angles_json(e.pose)}, {"points", points}};
    if (!e.controls.empty()) {
        nlohmann::json controls = nlohmann::json::array();
        for (const auto& [ij, abc] : e.controls)
            controls.push_back({ij.first, ij.second, abc.x, abc.y, abc.z});
        j["controls"] = controls;
    }
    return j;
}

std::map<std::string, Expression> load_expression_folder(const std::string& folder, std::vector<std::string>* warnings) {
    namespace fs = std::filesystem;
    if (!fs::is_directory(folder)) throw InputError(folder, "", "no expression library folder here");
    std::map<std::string, Expression> library;
    for (const fs::directory_entry& e : fs::directory_iterator(folder))
        if (e.is_regular_file() && e.path().extension() == ".json")
            library.emplace(e.path().stem().string(), load_expression_file(e.path().string(), warnings));
    return library;
}

}  // namespace kao
