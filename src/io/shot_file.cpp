// Shot file reading: a SAX pass that locates syntax errors by JSON pointer, then a typed walk of
// the document (Field) where every check says where it failed and what it expected.
#include "io/shot_file.h"
#include "base/error.h"
#include "io/exr_writer.h"
#include "io/frame_pattern.h"
#include <nlohmann/json.hpp>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

namespace kao {

namespace {

using nlohmann::json;

// ---------------------------------------------------------------------------------------------
// JSON pointers and value descriptions

std::string pointer_token(const std::string& key) {
    std::string out;
    for (char c : key) {
        if (c == '~')
            out += "~0";
        else if (c == '/')
            out += "~1";
        else
            out += c;
    }
    return out;
}

// A value as the message's "got ...": its JSON text, shortened.
std::string describe(const json& value) {
    constexpr size_t kMaxShown = 60;
    std::string text = value.dump();
    if (text.size() > kMaxShown) text = text.substr(0, kMaxShown - 3) + "...";
    return text;
}

// ---------------------------------------------------------------------------------------------
// Syntax pass: nlohmann's own errors carry a byte offset only; this SAX handler also tracks the
// JSON pointer being read, so an error (or a number too large for a double) says where it is.

class PointerTrackingSax : public nlohmann::json_sax<json> {
public:
    std::string problem_pointer, problem;
    std::optional<size_t> problem_byte;  // where, if the problem is not a whole key or value

    bool null() override { return value(); }
    bool boolean(bool) override { return value(); }
    bool number_integer(number_integer_t) override { return value(); }
    bool number_unsigned(number_unsigned_t) override { return value(); }
    bool number_float(number_float_t, const string_t&) override { return value(); }
    bool string(string_t&) override { return value(); }
    bool binary(binary_t&) override { return value(); }
    bool start_object(std::size_t) override { return open(true); }
    bool start_array(std::size_t) override { return open(false); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }
    bool key(string_t& name) override {
        Level& level = levels_.back();
        level.key = name;
        level.has_key = true;
        if (level.keys.insert(name).second) return true;
        return report(std::nullopt, "duplicate key \"" + name + "\"");
    }
    bool parse_error(std::size_t byte, const std::string& last_token,
                     const nlohmann::detail::exception& error) override {
        constexpr int kNumberOverflow = 406;  // nlohmann's out_of_range.406
        if (error.id == kNumberOverflow)      // `byte` is just past the number
            return report(byte - std::min(byte, last_token.size()),
                          "expected a finite number, got " + last_token);
        return report(std::nullopt, without_exception_prefix(error.what()));  // has line, column
    }

private:
    struct Level {
        bool is_object = false, has_key = false;
        std::string key;
        size_t index = 0;
        std::set<std::string> keys;
    };

    // A value ended: an array moves to its next index, an object waits for its next key.
    bool value() {
        if (levels_.empty()) return true;
        if (levels_.back().is_object)
            levels_.back().has_key = false;
        else
            ++levels_.back().index;
        return true;
    }
    bool open(bool is_object) {
        Level level;
        level.is_object = is_object;
        levels_.push_back(std::move(level));
        return true;
    }
    bool close() {
        levels_.pop_back();
        return value();
    }
    std::string pointer() const {
        std::string p;
        for (const Level& level : levels_) {
            if (level.is_object && level.has_key) p += "/" + pointer_token(level.key);
            if (!level.is_object) p += "/" + std::to_string(level.index);
        }
        return p;
    }
    bool report(std::optional<size_t> byte, const std::string& what) {
        problem_pointer = pointer();
        problem = what;
        problem_byte = byte;
        return false;
    }
    static std::string without_exception_prefix(const std::string& what) {
        const size_t end = what.find("] ");
        return what.rfind("[json.exception.", 0) == 0 && end != std::string::npos ? what.substr(end + 2)
                                                                                  : what;
    }

    std::vector<Level> levels_;
};

// "line L, column C" (both from 1, as nlohmann counts) of a byte offset from 0.
std::string line_and_column(const std::string& text, size_t byte) {
    byte = std::min(byte, text.size());
    const auto begin = text.begin(), at = text.begin() + std::ptrdiff_t(byte);
    const size_t line = size_t(std::count(begin, at, '\n')) + 1;
    const size_t line_start =
        size_t(std::find(std::make_reverse_iterator(at), text.rend(), '\n').base() - begin);
    return "line " + std::to_string(line) + ", column " + std::to_string(byte - line_start + 1);
}

json parse_json(const std::string& text, const std::string& file) {
    PointerTrackingSax sax;
    if (!json::sax_parse(text, &sax)) {
        std::string what = sax.problem;
        if (sax.problem_byte) what += " (" + line_and_column(text, *sax.problem_byte) + ")";
        throw InputError(file, sax.problem_pointer, what);
    }
    return json::parse(text);
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", std::string("cannot read the shot file: ") + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// ---------------------------------------------------------------------------------------------
// Unknown keys and suggestions

// Optimal string alignment distance (Levenshtein plus adjacent transpositions).
size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
    for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    }
    return d[a.size()][b.size()];
}

std::string unknown_key_message(const std::string& key, std::initializer_list<const char*> known) {
    constexpr size_t kMaxSuggestionDistance = 2;
    const char* closest = nullptr;
    size_t best = kMaxSuggestionDistance + 1;
    for (const char* k : known) {
        const size_t d = edit_distance(key, k);
        if (d < best) {
            best = d;
            closest = k;
        }
    }
    std::string message = "unknown key \"" + key + "\"";
    if (closest) return message + " (did you mean \"" + closest + "\"?)";
    std::string list;
    for (const char* k : known) list += std::string(list.empty() ? "" : ", ") + k;
    return message + " (expected one of " + list + ")";
}

// ---------------------------------------------------------------------------------------------
// Field: one value of the document with its pointer; its checks throw the InputErrors.

class Field {
public:
    Field(const json& value, std::string pointer, const std::string& file)
        : value_(value), pointer_(std::move(pointer)), file_(file) {}

    const json& value() const { return value_; }
    const std::string& pointer() const { return pointer_; }

    [[noreturn]] void fail(const std::string& what) const { throw InputError(file_, pointer_, what); }
    [[noreturn]] void expected(const std::string& expectation) const {
        fail("expected " + expectation + ", got " + describe(value_));
    }

    // An object whose keys are all among `known`.
    void expect_object(std::initializer_list<const char*> known, const std::string& expectation) const {
        if (!value_.is_object()) expected(expectation);
        for (const auto& member : value_.items()) {
            const bool is_known =
                std::any_of(known.begin(), known.end(), [&](const char* k) { return member.key() == k; });
            if (!is_known) at(member.key()).fail(unknown_key_message(member.key(), known));
        }
    }
    bool has(const std::string& key) const { return value_.contains(key); }
    Field at(const std::string& key) const {
        return Field(value_.at(key), pointer_ + "/" + pointer_token(key), file_);
    }
    Field required(const std::string& key, const std::string& expectation) const {
        if (!has(key)) fail("missing required key \"" + key + "\" (expected " + expectation + ")");
        return at(key);
    }

    // An array of `count` elements (any count if 0); its size.
    size_t expect_array(const std::string& expectation, size_t count = 0) const {
        if (!value_.is_array() || (count && value_.size() != count)) expected(expectation);
        return value_.size();
    }
    Field at(size_t index) const {
        return Field(value_.at(index), pointer_ + "/" + std::to_string(index), file_);
    }

    double number(const std::string& expectation) const {
        if (!value_.is_number()) expected(expectation);
        return value_.get<double>();  // finite: the syntax pass rejects overflow
    }
    long long integer(const std::string& expectation) const {
        const double n = number(expectation);
        if (n != std::floor(n) || std::abs(n) > 9.0e15) expected(expectation);
        return static_cast<long long>(n);
    }
    std::string string(const std::string& expectation) const {
        if (!value_.is_string()) expected(expectation);
        return value_.get<std::string>();
    }
    bool boolean(const std::string& expectation) const {
        if (!value_.is_boolean()) expected(expectation);
        return value_.get<bool>();
    }

private:
    const json& value_;
    std::string pointer_;
    const std::string& file_;
};

// ---------------------------------------------------------------------------------------------
// Typed values

const std::string kPositiveNumber = "a positive number";
const std::string kNonNegativeNumber = "a number >= 0";

double positive_number(const Field& f) {
    const double n = f.number(kPositiveNumber);
    if (!(n > 0)) f.expected(kPositiveNumber);
    return n;
}

double non_negative_number(const Field& f) {
    const double n = f.number(kNonNegativeNumber);
    if (n < 0) f.expected(kNonNegativeNumber);
    return n;
}

int integer_in(const Field& f, long long lo, long long hi, const std::string& expectation) {
    const long long n = f.integer(expectation);
    if (n < lo || n > hi) f.expected(expectation);
    return int(n);
}

// Three numbers, each checked by `element` (which throws at the element's own pointer).
template <class Check>
Vec3d triple(const Field& f, const std::string& expectation, Check element) {
    f.expect_array(expectation, 3);
    return Vec3d(element(f.at(size_t(0))), element(f.at(size_t(1))), element(f.at(size_t(2))));
}

Vec3d vec3(const Field& f, const std::string& expectation) {
    return triple(f, expectation, [](const Field& e) { return e.number("a number"); });
}

Vec3d color(const Field& f) { return triple(f, "a colour [r, g, b] of 3 numbers >= 0", non_negative_number); }

Vec3d unit_color(const Field& f) {
    const std::string in_range = "a number from 0 to 1";
    return triple(f, "a colour [r, g, b] of 3 numbers from 0 to 1", [&](const Field& e) {
        const double n = e.number(in_range);
        if (n < 0 || n > 1) e.expected(in_range);
        return n;
    });
}

// ---------------------------------------------------------------------------------------------
// Shot sections

void read_version(const Field& root) {
    const std::string expectation = "1 (the shot file version this kao reads)";
    const Field version = root.required("kao_shot", expectation);
    if (version.number(expectation) != kShotFileVersion) version.expected(expectation);
}

Format read_format(const Field& f) {
    const std::string side = "a positive integer up to " + std::to_string(kMaxImageSide);
    f.expect_object({"width", "height", "pixel_aspect"}, "an object {width, height, pixel_aspect}");
    Format format;
    format.width = integer_in(f.required("width", side), 1, kMaxImageSide, side);
    format.height = integer_in(f.required("height", side), 1, kMaxImageSide, side);
    if (f.has("pixel_aspect")) format.pixel_aspect = positive_number(f.at("pixel_aspect"));
    return format;
}

const std::string kFrameRate =
    "a frame rate: a positive integer like 25, a string like \"30000/1001\" or an array like "
    "[30000, 1001]";

// "25" or "30000/1001": positive integers that fit an int.
bool parse_rate_text(const std::string& text, FrameRate& rate) {
    const auto positive_int = [](const std::string& digits, int& out) {
        if (digits.empty() || digits.size() > 9 ||
            !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
            return false;
        out = std::stoi(digits);
        return out > 0;
    };
    const size_t slash = text.find('/');
    rate.denominator = 1;
    if (slash == std::string::npos) return positive_int(text, rate.numerator);
    return positive_int(text.substr(0, slash), rate.numerator) &&
           positive_int(text.substr(slash + 1), rate.denominator);
}

FrameRate read_fps(const Field& f) {
    constexpr long long kMaxInt = std::numeric_limits<int>::max();
    FrameRate rate;
    if (f.value().is_string()) {
        if (!parse_rate_text(f.value().get<std::string>(), rate)) f.expected(kFrameRate);
    } else if (f.value().is_array()) {
        f.expect_array(kFrameRate, 2);
        rate.numerator = integer_in(f.at(size_t(0)), 1, kMaxInt, "a positive integer");
        rate.denominator = integer_in(f.at(size_t(1)), 1, kMaxInt, "a positive integer");
    } else {
        rate.numerator = integer_in(f, 1, kMaxInt, kFrameRate);
    }
    return rate;
}

void read_frames(const Field& f, Shot& shot) {
    constexpr long long kMaxFrame = 100000000;
    const std::string expectation = "[start, end] with integers start <= end";
    f.expect_array(expectation, 2);
    shot.frame_start = integer_in(f.at(size_t(0)), -kMaxFrame, kMaxFrame, "an integer frame");
    shot.frame_end = integer_in(f.at(size_t(1)), -kMaxFrame, kMaxFrame, "an integer frame");
    if (shot.frame_start > shot.frame_end) f.expected(expectation);
}

// The output pattern, relative paths taken from the shot file's folder.
std::string read_output(const Field& root, const std::string& shot_path) {
    const std::filesystem::path shot(shot_path);
    std::filesystem::path out = shot.stem().string() + ".####.exr";
    if (root.has("output")) {
        const Field f = root.at("output");
        const std::string pattern = f.string("a file path pattern like \"renders/demo.####.exr\"");
        if (pattern.empty()) f.expected("a file path pattern like \"renders/demo.####.exr\"");
        try {
            has_frame_token(pattern);
        } catch (const InputError& e) {
            f.fail(e.what());
        }
        out = pattern;
    }
    if (out.is_absolute() || shot.parent_path().empty()) return out.lexically_normal().string();
    return (shot.parent_path() / out).lexically_normal().string();
}

RenderSettings read_render(const Field& f) {
    const std::string samples = "an integer from 1 to " + std::to_string(kMaxSamples);
    f.expect_object({"samples", "dicing_rate_px", "offscreen_dicing_scale", "compression", "filter_width_px"},
                    "an object of render settings");
    RenderSettings s;
    if (f.has("samples")) s.samples = integer_in(f.at("samples"), 1, kMaxSamples, samples);
    if (f.has("dicing_rate_px")) s.dicing_rate_px = positive_number(f.at("dicing_rate_px"));
    if (f.has("offscreen_dicing_scale"))
        s.offscreen_dicing_scale = positive_number(f.at("offscreen_dicing_scale"));
    if (f.has("filter_width_px")) s.filter_width_px = positive_number(f.at("filter_width_px"));
    if (f.has("compression")) {
        const Field c = f.at("compression");
        const std::string name = c.string("an EXR compression name like \"zip\"");
        try {
            s.compression = exr_compression_name(parse_exr_compression(name, ""));
        } catch (const InputError& e) {
            c.fail(e.what());
        }
    }
    return s;
}

// ---------------------------------------------------------------------------------------------
// Surfaces

Vec3d control_point(const Field& f) { return vec3(f, "a point [x, y, z] of 3 numbers"); }

BiquarticPatch read_patch(const Field& f, int degree) {
    const size_t count = size_t(degree + 1) * size_t(degree + 1);
    const std::string expectation =
        std::to_string(count) + " control points [x, y, z] (a degree " + std::to_string(degree) + " patch)";
    if (!f.value().is_array()) f.expected("an array of " + expectation);
    if (f.value().size() != count)
        f.fail("expected " + expectation + ", got " + std::to_string(f.value().size()) + " points");
    if (degree == 4) {
        BiquarticPatch::Net net;
        for (size_t i = 0; i < count; ++i) net[i] = control_point(f.at(i));
        return BiquarticPatch(net);
    }
    std::array<Vec3d, 16> net;
    for (size_t i = 0; i < count; ++i) net[i] = control_point(f.at(i));
    return BiquarticPatch::from_bicubic(net);
}

Vec3d scale_factors(const Field& f) {
    const std::string expectation = "a non-zero number or [sx, sy, sz] of non-zero numbers";
    if (f.value().is_array())
        return triple(f, expectation, [](const Field& e) {
            const double s = e.number("a non-zero number");
            if (s == 0) e.expected("a non-zero number");
            return s;
        });
    const double s = f.number(expectation);
    if (s == 0) f.expected(expectation);
    return Vec3d(s, s, s);
}

// 16 numbers, row-major, Imath's row-vector convention (translation in elements 12..14).
Mat4d read_matrix(const Field& f) {
    f.expect_array("16 numbers (a row-major 4x4 matrix, Imath row-vector convention)", 16);
    Mat4d m;
    for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = f.at(size_t(i)).number("a number");
    if (m[0][3] != 0 || m[1][3] != 0 || m[2][3] != 0 || m[3][3] != 1)
        f.fail(
            "expected an affine matrix: elements 3, 7, 11, 15 must be 0, 0, 0, 1 (row-major, "
            "row vectors: translation goes in elements 12, 13, 14; is it column-major?)");
    if (std::abs(m.determinant()) < 1e-300) f.fail("expected an invertible matrix, got a singular one");
    return m;
}

// Scale, then rotate (X, then Y, then Z: Imath's rotate), then translate.
Mat4d read_transform(const Field& f) {
    f.expect_object({"translate", "rotate_deg", "scale", "matrix"},
                    "an object {translate, rotate_deg, scale} or {matrix}");
    if (f.has("matrix")) {
        for (const char* other : {"translate", "rotate_deg", "scale"})
            if (f.has(other))
                f.at(other).fail("expected either \"matrix\" or translate/rotate_deg/scale, not both");
        return read_matrix(f.at("matrix"));
    }
    Mat4d scale, rotate, translate;
    if (f.has("scale")) scale.setScale(scale_factors(f.at("scale")));
    if (f.has("rotate_deg"))
        rotate.rotate(vec3(f.at("rotate_deg"), "angles [x, y, z] in degrees") * (kPi / 180));
    if (f.has("translate")) translate.setTranslation(vec3(f.at("translate"), "an offset [x, y, z]"));
    return scale * rotate * translate;
}

Surface read_surface(const Field& f) {
    f.expect_object({"name", "degree", "patches", "transform", "albedo"}, "a surface object");
    Surface s;
    if (f.has("name")) s.name = f.at("name").string("a name string");
    const std::string degree_expectation = "3 (bicubic, 16 points a patch) or 4 (biquartic, 25 points)";
    const int degree = integer_in(f.required("degree", degree_expectation), 3, 4, degree_expectation);
    const Field patches = f.required("patches", "an array of patches");
    if (patches.expect_array("an array of at least one patch") == 0)
        patches.expected("an array of at least one patch");
    for (size_t i = 0; i < patches.value().size(); ++i)
        s.patches.push_back(read_patch(patches.at(i), degree));
    if (f.has("transform")) s.transform = read_transform(f.at("transform"));
    if (f.has("albedo")) s.material.albedo = unit_color(f.at("albedo"));
    return s;
}

std::vector<Surface> read_surfaces(const Field& f) {
    const std::string expectation = "an array of at least one surface";
    if (f.expect_array(expectation) == 0) f.expected(expectation);
    std::vector<Surface> surfaces;
    for (size_t i = 0; i < f.value().size(); ++i) surfaces.push_back(read_surface(f.at(i)));
    return surfaces;
}

// ---------------------------------------------------------------------------------------------
// Camera

struct AimedKey {
    CameraKey key;
    CameraPath::Aim aim;
    const char* aim_name;
};

AimedKey read_camera_key(const Field& f) {
    f.expect_object({"frame", "position", "look_at", "rotation_deg", "roll_deg", "focal_mm"},
                    "a camera key object");
    AimedKey k{};
    k.key.frame = f.required("frame", "a frame number").number("a frame number");
    k.key.position = vec3(f.required("position", "a point [x, y, z]"), "a point [x, y, z]");
    if (f.has("focal_mm")) k.key.focal_mm = positive_number(f.at("focal_mm"));
    const bool by_look_at = f.has("look_at"), by_rotation = f.has("rotation_deg");
    if (by_look_at && by_rotation)
        f.at("rotation_deg").fail("expected either \"look_at\" or \"rotation_deg\", not both");
    if (!by_look_at && !by_rotation)
        f.fail("missing required key \"look_at\" or \"rotation_deg\" (expected the camera's aim)");
    if (by_rotation && f.has("roll_deg"))
        f.at("roll_deg")
            .fail("expected no \"roll_deg\" on a key aimed by \"rotation_deg\" (roll goes with \"look_at\")");
    if (by_look_at) {
        k.key.look_at = vec3(f.at("look_at"), "a point [x, y, z]");
        if (f.has("roll_deg")) k.key.roll_deg = f.at("roll_deg").number("an angle in degrees");
        k.aim = CameraPath::Aim::LookAt;
        k.aim_name = "look_at";
    } else {
        k.key.rotation_deg = vec3(f.at("rotation_deg"), "angles [x, y, z] in degrees");
        k.aim = CameraPath::Aim::Rotation;
        k.aim_name = "rotation_deg";
    }
    return k;
}

CameraPath read_camera(const Field& f) {
    f.expect_object({"filmback_mm", "keys"}, "a camera object {filmback_mm, keys}");
    double filmback_w = 36, filmback_h = 24;
    if (f.has("filmback_mm")) {
        const Field fb = f.at("filmback_mm");
        fb.expect_array("a filmback [width, height] in mm", 2);
        filmback_w = positive_number(fb.at(size_t(0)));
        filmback_h = positive_number(fb.at(size_t(1)));
    }
    const Field keys = f.required("keys", "an array of at least one camera key");
    if (keys.expect_array("an array of at least one camera key") == 0)
        keys.expected("an array of at least one camera key");
    std::vector<CameraKey> path;
    AimedKey first{};
    for (size_t i = 0; i < keys.value().size(); ++i) {
        const Field key = keys.at(i);
        const AimedKey k = read_camera_key(key);
        if (i == 0) first = k;
        if (k.aim != first.aim)
            key.at(k.aim_name)
                .fail(std::string("expected \"") + first.aim_name + "\" like " +
                      keys.at(size_t(0)).pointer() + " (all keys of a camera path aim the same way), got \"" +
                      k.aim_name + "\"");
        if (i > 0 && !(k.key.frame > path.back().frame)) {
            std::ostringstream after;
            after << "a frame after " << path.back().frame << " (key frames strictly increase)";
            key.at("frame").expected(after.str());
        }
        path.push_back(k.key);
    }
    return CameraPath(std::move(path), first.aim, filmback_w, filmback_h);
}

// ---------------------------------------------------------------------------------------------
// Lights

DistantLight read_light(const Field& f) {
    f.expect_object({"direction", "color", "intensity"}, "a light object {direction, color, intensity}");
    DistantLight light;
    if (f.has("direction")) {
        const Field d = f.at("direction");
        const std::string expectation = "a non-zero direction [x, y, z] toward the light";
        const Vec3d direction = vec3(d, expectation);
        if (direction.length() == 0) d.expected(expectation);
        light.direction = direction.normalized();
    }
    if (f.has("color")) light.color = color(f.at("color"));
    if (f.has("intensity")) light.intensity = non_negative_number(f.at("intensity"));
    return light;
}

Sky read_sky(const Field& f) {
    f.expect_object({"color", "intensity", "visible"}, "a sky object {color, intensity, visible}");
    Sky sky;
    if (f.has("color")) sky.color = color(f.at("color"));
    if (f.has("intensity")) sky.intensity = non_negative_number(f.at("intensity"));
    if (f.has("visible")) sky.visible = f.at("visible").boolean("true or false");
    return sky;
}

Shot read_shot(const Field& root, const std::string& path) {
    const std::string top_level = "a JSON object at the top level";
    if (!root.value().is_object()) root.expected(top_level);
    read_version(root);  // first: a newer file's new keys are not "unknown key" mistakes
    root.expect_object(
        {"kao_shot", "format", "fps", "frames", "output", "render", "surfaces", "camera", "light", "sky"},
        top_level);
    Shot shot;
    shot.path = path;
    shot.format = read_format(root.required("format", "an object {width, height, pixel_aspect}"));
    shot.rate = read_fps(root.required("fps", kFrameRate));
    read_frames(root.required("frames", "[start, end]"), shot);
    shot.output = read_output(root, path);
    if (root.has("render")) shot.settings = read_render(root.at("render"));
    shot.surfaces = read_surfaces(root.required("surfaces", "an array of at least one surface"));
    shot.camera = read_camera(root.required("camera", "a camera object {filmback_mm, keys}"));
    if (root.has("light")) shot.light = read_light(root.at("light"));
    if (root.has("sky")) shot.sky = read_sky(root.at("sky"));
    return shot;
}

}  // namespace

Shot load_shot(const std::string& path) {
    const json document = parse_json(read_text(path), path);
    return read_shot(Field(document, "", path), path);
}

}  // namespace kao
