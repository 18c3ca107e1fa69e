// Frame range parsing: a tiny hand-written scanner over "item[,item...]".
#include "io/frame_range.h"
#include "base/error.h"
#include <cctype>
#include <climits>
#include <optional>
#include <unordered_set>

namespace kao {

namespace {

// One comma-separated item: first..last every `step` frames.
struct RangeItem {
    long long first = 0, last = 0, step = 1;
};

// Reads characters of one item left to right.
class ItemScanner {
public:
    explicit ItemScanner(const std::string& item) : s_(item) {}

    // An optionally negative decimal integer within int range.
    std::optional<long long> integer() {
        size_t p = pos_;
        const bool negative = p < s_.size() && s_[p] == '-';
        if (negative) ++p;
        const size_t digits_start = p;
        long long value = 0;
        while (p < s_.size() && std::isdigit(static_cast<unsigned char>(s_[p]))) {
            value = value * 10 + (s_[p] - '0');
            if (value > INT_MAX) return std::nullopt;
            ++p;
        }
        if (p == digits_start) return std::nullopt;
        pos_ = p;
        return negative ? -value : value;
    }
    bool accept(char c) {
        if (pos_ < s_.size() && s_[pos_] == c) {
            ++pos_;
            return true;
        }
        return false;
    }
    bool at_end() const { return pos_ == s_.size(); }

private:
    const std::string& s_;
    size_t pos_ = 0;
};

std::string trimmed(const std::string& s) {
    size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
    return s.substr(b, e - b);
}

std::optional<RangeItem> parse_item(const std::string& item) {
    ItemScanner scan(item);
    RangeItem r;
    const auto first = scan.integer();
    if (!first) return std::nullopt;
    r.first = r.last = *first;
    if (scan.at_end()) return r;
    if (!scan.accept('-')) return std::nullopt;
    const auto last = scan.integer();
    if (!last || *last < r.first) return std::nullopt;
    r.last = *last;
    if (scan.accept('x')) {
        const auto step = scan.integer();
        if (!step || *step < 1) return std::nullopt;
        r.step = *step;
    }
    if (!scan.at_end()) return std::nullopt;
    return r;
}

std::vector<std::string> split_commas(const std::string& text) {
    std::vector<std::string> items;
    size_t start = 0;
    for (;;) {
        const size_t comma = text.find(',', start);
        items.push_back(trimmed(text.substr(start, comma - start)));
        if (comma == std::string::npos) return items;
        start = comma + 1;
    }
}

}  // namespace

std::vector<int> parse_frame_range(const std::string& text, const std::string& source) {
    const auto bad = [&] {
        return InputError(source, "",
                          "expected a frame range like 1-100, 1-100x5 or 1,5,9-12, got \"" + text + "\"");
    };
    std::vector<int> frames;
    std::unordered_set<int> seen;
    long long expanded = 0;
    for (const std::string& item : split_commas(text)) {
        const auto range = parse_item(item);
        if (!range) throw bad();
        expanded += (range->last - range->first) / range->step + 1;
        if (expanded > kMaxFramesInRange)
            throw InputError(source, "",
                             "frame range \"" + text + "\" names more than " +
                                 std::to_string(kMaxFramesInRange) + " frames");
        for (long long f = range->first; f <= range->last; f += range->step)
            if (seen.insert(int(f)).second) frames.push_back(int(f));
    }
    return frames;
}

}  // namespace kao
