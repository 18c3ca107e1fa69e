// Frame pattern scanning and expansion.
#include "io/frame_pattern.h"
#include "base/error.h"
#include <algorithm>
#include <cctype>
#include <optional>

namespace kao {

namespace {

constexpr size_t kMaxPrintfWidthDigits = 2;

// Where a frame token sits in the pattern and how it pads.
struct FrameToken {
    size_t begin = 0, length = 0;
    int width = 0;
    bool zero_pad = true;
};

// The printf token starting at the '%' at `at`: '%', optional digits (a leading 0 means zero
// padding), then 'd'.
FrameToken printf_token(const std::string& pattern, size_t at) {
    size_t p = at + 1;
    while (p < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[p]))) ++p;
    const std::string digits = pattern.substr(at + 1, p - at - 1);
    if (p >= pattern.size() || pattern[p] != 'd' || digits.size() > kMaxPrintfWidthDigits) {
        const size_t shown_end = std::min(pattern.size(), p + 1);
        throw InputError("", "",
                         "malformed frame token \"" + pattern.substr(at, shown_end - at) + "\" in \"" +
                             pattern + "\"; expected #### or a printf-style %d, %4d or %04d");
    }
    FrameToken t;
    t.begin = at;
    t.length = p + 1 - at;
    t.width = digits.empty() ? 0 : std::stoi(digits);
    t.zero_pad = !digits.empty() && digits[0] == '0';
    return t;
}

// The last frame token, checking that every '%' in the pattern is a well-formed token.
std::optional<FrameToken> last_frame_token(const std::string& pattern) {
    std::optional<FrameToken> last;
    size_t p = 0;
    while (p < pattern.size()) {
        if (pattern[p] == '#') {
            const size_t end = pattern.find_first_not_of('#', p);
            const size_t run = (end == std::string::npos ? pattern.size() : end) - p;
            last = FrameToken{p, run, int(run), true};
            p += run;
        } else if (pattern[p] == '%') {
            last = printf_token(pattern, p);
            p += last->length;
        } else {
            ++p;
        }
    }
    return last;
}

// The frame as printf's %d, %Nd or %0Nd would write it.
std::string padded_frame(int frame, int width, bool zero_pad) {
    const bool negative = frame < 0;
    std::string digits = std::to_string(negative ? -static_cast<long long>(frame) : frame);
    const size_t used = digits.size() + (negative ? 1 : 0);
    const size_t fill = width > 0 && size_t(width) > used ? size_t(width) - used : 0;
    if (zero_pad) return (negative ? "-" : "") + std::string(fill, '0') + digits;
    return std::string(fill, ' ') + (negative ? "-" : "") + digits;
}

}  // namespace

bool has_frame_token(const std::string& pattern) { return last_frame_token(pattern).has_value(); }

std::string expand_frame_pattern(const std::string& pattern, int frame) {
    const auto token = last_frame_token(pattern);
    if (!token) return pattern;
    std::string out = pattern;
    out.replace(token->begin, token->length, padded_frame(frame, token->width, token->zero_pad));
    return out;
}

}  // namespace kao
