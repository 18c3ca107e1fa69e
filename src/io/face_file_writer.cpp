// Face file writing for `kao edit`: a new file for two photos, and a file's text with its points
// changed in place. The points are edited in the text itself, not by dumping a parsed document:
// a dump would rewrite every number in its own digits (nlohmann writes 358.5375497421077 as
// 358.53754974210767) and every object in its own layout, so a one-point change would touch the
// whole file. Here only a changed coordinate's digits change; an added or removed point rewrites
// the separators of its photo's points object alone.
#include "io/face_file.h"
#include "base/error.h"
#include <nlohmann/json.hpp>
#include <cmath>
#include <vector>

namespace kao {

namespace {

// Byte ranges in a JSON text that nlohmann has already accepted (so the scanner checks nothing).
struct Span {
    size_t begin = 0, end = 0;
};

class JsonText {
public:
    explicit JsonText(const std::string& text) : t_(text) {}

    size_t skip_space(size_t i) const {
        while (i < t_.size() && (t_[i] == ' ' || t_[i] == '\n' || t_[i] == '\r' || t_[i] == '\t')) ++i;
        return i;
    }
    // The value starting at (or after spaces from) `i`.
    Span value(size_t i) const {
        i = skip_space(i);
        const size_t begin = i;
        if (t_[i] == '"') return {begin, string_end(i)};
        if (t_[i] == '{' || t_[i] == '[') {
            int depth = 0;
            for (; i < t_.size(); ++i) {
                if (t_[i] == '"') i = string_end(i) - 1;
                else if (t_[i] == '{' || t_[i] == '[') ++depth;
                else if ((t_[i] == '}' || t_[i] == ']') && --depth == 0) return {begin, i + 1};
            }
        }
        while (i < t_.size() && t_[i] != ',' && t_[i] != '}' && t_[i] != ']' && t_[i] != ' ' && t_[i] != '\n' &&
               t_[i] != '\r' && t_[i] != '\t')
            ++i;
        return {begin, i};
    }
    // An object's members in order: each key (as written between its quotes) and its value.
    std::vector<std::pair<std::string, Span>> members(Span object) const {
        std::vector<std::pair<std::string, Span>> out;
        size_t i = skip_space(object.begin + 1);
        while (t_[i] == '"') {
            const size_t key_end = string_end(i);
            const std::string key = t_.substr(i + 1, key_end - i - 2);
            const Span v = value(skip_space(key_end) + 1);  // past the colon
            out.push_back({key, v});
            i = skip_space(v.end);
            if (t_[i] == ',') i = skip_space(i + 1);
        }
        return out;
    }
    // The value at a path of object keys from the root.
    Span at(const std::vector<std::string>& path) const {
        Span v = value(0);
        for (const std::string& key : path) {
            bool found = false;
            for (const auto& [k, member] : members(v))
                if (k == key) {
                    v = member;
                    found = true;
                    break;
                }
            if (!found) throw RenderError("face file text: no \"" + key + "\" to write the points into");
        }
        return v;
    }
    // The spaces before the line that holds byte `i`.
    std::string indent_of(size_t i) const {
        const size_t line = t_.rfind('\n', i);
        const size_t start = line == std::string::npos ? 0 : line + 1;
        size_t end = start;
        while (end < t_.size() && (t_[end] == ' ' || t_[end] == '\t')) ++end;
        return t_.substr(start, end - start);
    }

private:
    size_t string_end(size_t i) const {  // one past the closing quote of the string at i
        for (++i; i < t_.size(); ++i) {
            if (t_[i] == '\\') ++i;
            else if (t_[i] == '"') return i + 1;
        }
        return i;
    }
    const std::string& t_;
};

std::string number_text(double x) { return nlohmann::json(x).dump(); }

// A point's array as it was written, with the digits of each coordinate that changed replaced.
std::string edited_pixel(const JsonText& json, const std::string& text, Span array, const Vec2d& px) {
    const std::vector<double> want = {px.x, px.y};
    std::string out;
    size_t copied = array.begin;
    size_t i = json.skip_space(array.begin + 1);
    for (int k = 0; k < 2; ++k) {
        const Span n = json.value(i);
        const double was = std::strtod(text.substr(n.begin, n.end - n.begin).c_str(), nullptr);
        if (was != want[size_t(k)]) {
            out += text.substr(copied, n.begin - copied) + number_text(want[size_t(k)]);
            copied = n.end;
        }
        i = json.skip_space(n.end) + 1;  // past the comma
    }
    return out + text.substr(copied, array.end - copied);
}

// A new point's array, laid out as a two-space dump lays it out at `indent`.
std::string new_pixel(const Vec2d& px, const std::string& indent) {
    return "[\n" + indent + "  " + number_text(px.x) + ",\n" + indent + "  " + number_text(px.y) + "\n" + indent + "]";
}

// `text` with the points object of `photo` holding exactly `placed`.
std::string with_photo_points(const std::string& text, const char* photo, const std::map<std::string, Vec2d>& placed) {
    const JsonText json(text);
    const Span object = json.at({"photos", photo, "points"});
    const auto members = json.members(object);
    std::map<std::string, bool> kept;
    for (const auto& m : members) kept[m.first] = placed.count(m.first) > 0;
    bool same_names = members.size() == placed.size();
    for (const auto& m : members) same_names = same_names && kept[m.first];
    if (same_names) {  // moves only: each changed array edited where it is
        std::string out;
        size_t copied = 0;
        for (const auto& [name, span] : members) {
            out += text.substr(copied, span.begin - copied) + edited_pixel(json, text, span, placed.at(name));
            copied = span.end;
        }
        return out + text.substr(copied);
    }
    // Points added or removed: the object laid out again, the kept points' arrays as they were.
    const std::string outer = json.indent_of(object.begin);
    const std::string inner = members.empty() ? outer + "  " : json.indent_of(members.front().second.begin);
    std::vector<std::string> items;
    for (const auto& [name, span] : members)
        if (kept[name]) items.push_back("\"" + name + "\": " + edited_pixel(json, text, span, placed.at(name)));
    for (const Landmark& l : landmark_table()) {
        const auto p = placed.find(l.name);
        if (p != placed.end() && !kept.count(l.name)) items.push_back("\"" + l.name + "\": " + new_pixel(p->second, inner));
    }
    std::string body = "{";
    for (size_t k = 0; k < items.size(); ++k) body += (k ? ",\n" : "\n") + inner + items[k];
    body += items.empty() ? "}" : "\n" + outer + "}";
    return text.substr(0, object.begin) + body + text.substr(object.end);
}

}  // namespace

std::string new_face_file_text(const std::string& name, const std::string& front_image, const std::string& side_image) {
    nlohmann::ordered_json face = {{"kao_face", 1}, {"name", name}};
    face["photos"]["front"] = {{"image", front_image}, {"color_space", "sRGB"}, {"points", nlohmann::ordered_json::object()}};
    face["photos"]["side"] = {{"image", side_image},
                              {"color_space", "sRGB"},
                              {"shows", "right"},
                              {"points", nlohmann::ordered_json::object()}};
    return face.dump(2) + "\n";
}

std::string face_file_with_points(const std::string& text, const FacePhotos& photos) {
    return with_photo_points(with_photo_points(text, "front", photos.front.points), "side", photos.side.points);
}

}  // namespace kao
