// .chan reading: line by line, every column parsed as a number (locale-independent).
#include "io/chan_file.h"
#include "base/error.h"
#include "base/file_read.h"
#include <charconv>
#include <cmath>
#include <cstring>
#include <sstream>

namespace kao {

namespace {

constexpr size_t kPoseColumns = 7;  // frame tx ty tz rx ry rz
const std::string kColumns = "frame tx ty tz rx ry rz";

std::string line_at(int line) { return "line " + std::to_string(line); }

std::string shown(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

std::string columns_named(size_t count) { return kColumns + (count > kPoseColumns ? " vfov_deg" : ""); }

// The line's whitespace-separated words; none for a blank line or a '#' comment.
std::vector<std::string> words_of(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> words;
    for (std::string w; in >> w;) {
        if (words.empty() && w[0] == '#') return {};
        words.push_back(w);
    }
    return words;
}

double number_in(const std::string& word, const std::string& path, int line, size_t column) {
    double v = 0;
    const char* end = word.data() + word.size();
    const auto [stop, error] = std::from_chars(word.data(), end, v);
    if (error != std::errc() || stop != end || !std::isfinite(v))
        throw InputError(path, line_at(line), "column " + std::to_string(column + 1) + " is \"" + word +
                                                  "\": expected a finite number");
    return v;
}

ChanSample sample_of(const std::vector<std::string>& words, const std::string& path, int line) {
    double v[kPoseColumns + 1] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (size_t c = 0; c < words.size(); ++c) v[c] = number_in(words[c], path, line, c);
    ChanSample s;
    s.frame = v[0];
    s.translate = Vec3d(v[1], v[2], v[3]);
    s.rotate_deg = Vec3d(v[4], v[5], v[6]);
    s.vfov_deg = v[7];
    s.line = line;
    if (words.size() > kPoseColumns && !(s.vfov_deg > 0 && s.vfov_deg < 180))
        throw InputError(path, line_at(line), "vfov_deg (column 8) is " + words[7] +
                                                  ": expected a vertical field of view between 0 and 180 degrees");
    return s;
}

}  // namespace

ChanFile load_chan_file(const std::string& path) {
    std::istringstream in(read_text_file(path, ".chan file"));
    ChanFile file;
    size_t columns = 0;
    int line = 0;
    for (std::string text; std::getline(in, text);) {
        ++line;
        const std::vector<std::string> words = words_of(text);
        if (words.empty()) continue;
        if (words.size() != kPoseColumns && words.size() != kPoseColumns + 1)
            throw InputError(path, line_at(line), std::to_string(words.size()) + " columns: expected 8 (" +
                                                      columns_named(8) + ") or 7 (without vfov_deg)");
        if (columns == 0) columns = words.size();
        if (words.size() != columns)
            throw InputError(path, line_at(line), std::to_string(words.size()) + " columns: expected " +
                                                      std::to_string(columns) + " (" + columns_named(columns) +
                                                      ") like " + line_at(file.samples.front().line));
        const ChanSample s = sample_of(words, path, line);
        if (!file.samples.empty() && !(s.frame > file.samples.back().frame))
            throw InputError(path, line_at(line), "frame " + words[0] + " after frame " +
                                                      shown(file.samples.back().frame) + " on " +
                                                      line_at(file.samples.back().line) +
                                                      ": expected frames that increase line by line");
        file.samples.push_back(s);
    }
    if (in.bad()) throw InputError(path, "", "cannot read the .chan file: read error");
    if (file.samples.empty())
        throw InputError(path, "", "no lines: expected one line per frame, " + columns_named(8) + " (vfov_deg optional)");
    file.has_vfov = columns > kPoseColumns;
    return file;
}

}  // namespace kao
