// Validated JSON input files: the SAX syntax pass that locates errors by JSON pointer, and the
// JsonField checks with their messages (unknown keys with suggestions, expectations, typed values).
#include "io/json_document.h"
#include "base/error.h"
#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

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
    const std::string closest = closest_name(key, std::vector<std::string>(known.begin(), known.end()));
    std::string message = "unknown key \"" + key + "\"";
    if (!closest.empty()) return message + " (did you mean \"" + closest + "\"?)";
    std::string list;
    for (const char* k : known) list += std::string(list.empty() ? "" : ", ") + k;
    return message + " (expected one of " + list + ")";
}

const std::string kPositiveNumber = "a positive number";
const std::string kNonNegativeNumber = "a number >= 0";

}  // namespace

// ---------------------------------------------------------------------------------------------
// JsonField: structure and scalars

void JsonField::fail(const std::string& what) const { throw InputError(file_, pointer_, what); }

void JsonField::expected(const std::string& expectation) const {
    fail("expected " + expectation + ", got " + describe(value_));
}

void JsonField::expect_object(std::initializer_list<const char*> known,
                              const std::string& expectation) const {
    if (!value_.is_object()) expected(expectation);
    for (const auto& member : value_.items()) {
        const bool is_known =
            std::any_of(known.begin(), known.end(), [&](const char* k) { return member.key() == k; });
        if (!is_known) at(member.key()).fail(unknown_key_message(member.key(), known));
    }
}

JsonField JsonField::at(const std::string& key) const {
    return JsonField(value_.at(key), pointer_ + "/" + pointer_token(key), file_);
}

JsonField JsonField::required(const std::string& key, const std::string& expectation) const {
    if (!has(key)) fail("missing required key \"" + key + "\" (expected " + expectation + ")");
    return at(key);
}

size_t JsonField::expect_array(const std::string& expectation, size_t count) const {
    if (!value_.is_array() || (count && value_.size() != count)) expected(expectation);
    return value_.size();
}

JsonField JsonField::at(size_t index) const {
    return JsonField(value_.at(index), pointer_ + "/" + std::to_string(index), file_);
}

double JsonField::number(const std::string& expectation) const {
    if (!value_.is_number()) expected(expectation);
    return value_.get<double>();  // finite: the syntax pass rejects overflow
}

long long JsonField::integer(const std::string& expectation) const {
    const double n = number(expectation);
    if (n != std::floor(n) || std::abs(n) > 9.0e15) expected(expectation);
    return static_cast<long long>(n);
}

std::string JsonField::string(const std::string& expectation) const {
    if (!value_.is_string()) expected(expectation);
    return value_.get<std::string>();
}

bool JsonField::boolean(const std::string& expectation) const {
    if (!value_.is_boolean()) expected(expectation);
    return value_.get<bool>();
}

// ---------------------------------------------------------------------------------------------
// JsonField: typed values

double JsonField::positive_number() const {
    const double n = number(kPositiveNumber);
    if (!(n > 0)) expected(kPositiveNumber);
    return n;
}

double JsonField::non_negative_number() const {
    const double n = number(kNonNegativeNumber);
    if (n < 0) expected(kNonNegativeNumber);
    return n;
}

int JsonField::integer_in(long long lo, long long hi, const std::string& expectation) const {
    const long long n = integer(expectation);
    if (n < lo || n > hi) expected(expectation);
    return int(n);
}

double JsonField::number_in(double lo, double hi, const std::string& expectation) const {
    const double x = number(expectation);
    if (x < lo || x > hi) expected(expectation);
    return x;
}

Vec3d JsonField::vec3(const std::string& expectation) const {
    return triple(expectation, [](const JsonField& e) { return e.number("a number"); });
}

Vec3d JsonField::color() const {
    return triple("a colour [r, g, b] of 3 numbers >= 0",
                  [](const JsonField& e) { return e.non_negative_number(); });
}

Vec3d JsonField::unit_color() const {
    const std::string in_range = "a number from 0 to 1";
    return triple("a colour [r, g, b] of 3 numbers from 0 to 1", [&](const JsonField& e) {
        const double n = e.number(in_range);
        if (n < 0 || n > 1) e.expected(in_range);
        return n;
    });
}

// ---------------------------------------------------------------------------------------------
// Documents

JsonDocument::JsonDocument(const std::string& text, std::string file)
    : file_(std::move(file)), value_(parse_json(text, file_)) {}

JsonDocument load_json_file(const std::string& path, const std::string& kind) {
    return JsonDocument(read_text_file(path, kind), path);
}

std::string closest_name(const std::string& name, const std::vector<std::string>& candidates) {
    constexpr size_t kMaxSuggestionDistance = 2;
    std::string closest;
    size_t best = kMaxSuggestionDistance + 1;
    for (const std::string& c : candidates) {
        const size_t d = edit_distance(name, c);
        if (d < best) {
            best = d;
            closest = c;
        }
    }
    return closest;
}

std::string quoted_list(const std::vector<std::string>& names) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "\"" : ", \"") + n + "\"";
    return list;
}

}  // namespace kao
