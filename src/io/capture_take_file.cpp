// Live Link Face CSV reading: the header's columns found by name, every row's cells checked
// and converted (timecode to seconds since midnight, angles to kao's degrees).
#include "io/capture_take_file.h"
#include "base/error.h"
#include "io/json_document.h"
#include "scene/timecode.h"
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

namespace kao {

namespace {

// The angle columns after the 52 weights, as Live Link Face names them.
const std::vector<std::string> kAngleColumns = {"HeadYaw",     "HeadPitch",    "HeadRoll",
                                                "LeftEyeYaw",  "LeftEyePitch", "LeftEyeRoll",
                                                "RightEyeYaw", "RightEyePitch", "RightEyeRoll"};

std::string live_link_name(const std::string& kao_name) {
    std::string n = kao_name;
    n[0] = char(std::toupper(static_cast<unsigned char>(n[0])));
    return n;
}

// Every column a take must have, in Live Link Face's spelling.
std::vector<std::string> expected_columns() {
    std::vector<std::string> names = {"Timecode", "BlendShapeCount"};
    for (const std::string& n : arkit_shape_names()) names.push_back(live_link_name(n));
    names.insert(names.end(), kAngleColumns.begin(), kAngleColumns.end());
    return names;
}

struct CsvLine {
    int number = 0;  // 1-based
    std::vector<std::string> cells;
};

std::vector<std::string> cells_of(const std::string& text) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream in(text);
    while (std::getline(in, cell, ',')) {
        const size_t a = cell.find_first_not_of(" \t"), b = cell.find_last_not_of(" \t");
        cells.push_back(a == std::string::npos ? std::string() : cell.substr(a, b - a + 1));
    }
    if (!text.empty() && text.back() == ',') cells.push_back("");
    return cells;
}

// The file's non-blank lines, split into cells ('\r' of CRLF files and a leading BOM dropped).
std::vector<CsvLine> lines_of(const std::string& bytes) {
    std::vector<CsvLine> lines;
    std::istringstream in(bytes);
    int number = 0;
    for (std::string text; std::getline(in, text);) {
        ++number;
        if (!text.empty() && text.back() == '\r') text.pop_back();
        if (number == 1 && text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // a UTF-8 byte order mark
        if (text.find_first_not_of(" \t") == std::string::npos) continue;
        lines.push_back({number, cells_of(text)});
    }
    return lines;
}

// The header's columns: each expected name's cell index.
class Columns {
public:
    Columns(const CsvLine& header, const std::string& path) : names_(header.cells) {
        const std::vector<std::string> expected = expected_columns();
        for (size_t c = 0; c < names_.size(); ++c) {
            const std::string& name = names_[c];
            if (std::find(expected.begin(), expected.end(), name) == expected.end()) {
                const std::string near = closest_name(name, expected);
                throw InputError(path, place(header.number, c), "unknown column \"" + name + "\"" +
                                     (near.empty() ? "" : " (did you mean \"" + near + "\"?)") +
                                     ": expected Live Link Face's columns (Timecode, BlendShapeCount, the 52 ARKit "
                                     "names such as EyeBlinkLeft, HeadYaw ... RightEyeRoll)");
            }
            if (!index_.emplace(name, c).second)
                throw InputError(path, place(header.number, c),
                                 "column \"" + name + "\" again (first at column " + std::to_string(index_[name] + 1) + ")");
        }
        for (const std::string& name : expected)
            if (!index_.count(name))
                throw InputError(path, "line " + std::to_string(header.number),
                                 "missing column \"" + name + "\": a Live Link Face take has " +
                                     std::to_string(expected.size()) + " columns, this header " +
                                     std::to_string(names_.size()));
    }
    size_t at(const std::string& name) const { return index_.at(name); }
    size_t count() const { return names_.size(); }
    // "line L, column C (Name)"
    std::string place(int line, size_t column) const {
        std::string s = "line " + std::to_string(line) + ", column " + std::to_string(column + 1);
        if (column < names_.size() && !names_[column].empty()) s += " (" + names_[column] + ")";
        return s;
    }

private:
    std::vector<std::string> names_;
    std::map<std::string, size_t> index_;
};

struct RowReader {
    const std::string& path;
    const Columns& columns;
    const CsvLine& line;

    double number(const std::string& name) const {
        const size_t c = columns.at(name);
        const std::string& cell = line.cells[c];
        double v = 0;
        const char* end = cell.data() + cell.size();
        const auto [stop, error] = std::from_chars(cell.data(), end, v);
        if (cell.empty() || error != std::errc() || stop != end || !std::isfinite(v))
            throw InputError(path, columns.place(line.number, c), "\"" + cell + "\": expected a finite number");
        return v;
    }
    // The timecode cell as seconds since midnight at `rate`.
    double seconds(const FrameRate& rate) const {
        const size_t c = columns.at("Timecode");
        const std::string& cell = line.cells[c];
        const size_t dot = cell.find('.');
        Timecode tc;
        double fraction = 0;
        bool ok = parse_timecode(cell.substr(0, dot), rate, tc);
        if (ok && dot != std::string::npos) {
            const std::string digits = cell.substr(dot + 1);
            ok = !digits.empty() && digits.size() < 10 && digits.find_first_not_of("0123456789") == std::string::npos;
            for (size_t k = digits.size(); ok && k-- > 0;) fraction = (fraction + (digits[k] - '0')) / 10;
        }
        if (!ok)
            throw InputError(path, columns.place(line.number, c),
                             "\"" + cell + "\": expected a timecode HH:MM:SS:FF or HH:MM:SS:FF.fff at the take's " +
                                 std::to_string(nominal_fps(rate)) + " fps (frames 00 to " +
                                 std::to_string(nominal_fps(rate) - 1) + "; the shot's take \"fps\" sets the rate)");
        return seconds_since_midnight(tc, rate, fraction);
    }
};

// Live Link Face's normalised angle (-1..1 for -180..180 degrees) in kao's sign: see the header.
double degrees_of(double normalised) { return -180.0 * normalised; }

CaptureSample sample_of(const RowReader& row, const FrameRate& rate) {
    CaptureSample s;
    s.seconds = row.seconds(rate);
    row.number("BlendShapeCount");
    for (size_t k = 0; k < kArkitShapeCount; ++k) s.weights[k] = row.number(live_link_name(arkit_shape_names()[k]));
    s.angles.head_yaw_deg = degrees_of(row.number("HeadYaw"));
    s.angles.head_pitch_deg = degrees_of(row.number("HeadPitch"));
    s.angles.head_roll_deg = degrees_of(row.number("HeadRoll"));
    const char* eyes[2] = {"LeftEye", "RightEye"};  // index 0: the subject's left, as FacePose
    for (int e = 0; e < 2; ++e) {
        s.angles.eye_yaw_deg[e] = degrees_of(row.number(std::string(eyes[e]) + "Yaw"));
        s.angles.eye_pitch_deg[e] = degrees_of(row.number(std::string(eyes[e]) + "Pitch"));
        row.number(std::string(eyes[e]) + "Roll");
    }
    return s;
}

void check_cell_count(const CsvLine& line, const Columns& columns, const std::string& path) {
    if (line.cells.size() == columns.count()) return;
    const size_t first_wrong = std::min(line.cells.size(), columns.count());
    const std::string count = std::to_string(line.cells.size()) + " cells, expected " +
                              std::to_string(columns.count()) + " like the header";
    throw InputError(path, columns.place(line.number, first_wrong),
                     line.cells.size() < columns.count() ? "the row ends early: " + count : "a cell past the header's last column: " + count);
}

}  // namespace

CaptureTake load_capture_take_csv(const std::string& path, const FrameRate& rate) {
    const std::vector<CsvLine> lines = lines_of(read_text_file(path, "capture take"));
    if (lines.empty()) throw InputError(path, "", "empty: expected a Live Link Face CSV (a header row, then samples)");
    const Columns columns(lines.front(), path);
    CaptureTake take;
    take.file = path;
    take.clock = CaptureTake::Clock::TimeOfDay;
    take.has_curve.fill(true);
    take.records_eyes = true;
    for (size_t i = 1; i < lines.size(); ++i) {
        check_cell_count(lines[i], columns, path);
        const RowReader row{path, columns, lines[i]};
        const CaptureSample s = sample_of(row, rate);
        if (!take.samples.empty() && !(s.seconds > take.samples.back().seconds))
            throw InputError(path, columns.place(lines[i].number, columns.at("Timecode")),
                             "timecode " + lines[i].cells[columns.at("Timecode")] + " is not after " +
                                 lines[i - 1].cells[columns.at("Timecode")] + " on line " +
                                 std::to_string(lines[i - 1].number) + ": expected timecodes that increase row by row");
        take.samples.push_back(s);
    }
    if (take.samples.empty()) throw InputError(path, "", "a header and no samples: expected one row per captured frame");
    return take;
}

}  // namespace kao
