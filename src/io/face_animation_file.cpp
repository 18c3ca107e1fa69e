// Reading a shot face's animation; the expressions it names are loaded from the folder.
#include "io/face_animation_file.h"
#include "base/error.h"
#include "base/warnings.h"
#include "io/expression_file.h"
#include "io/shot_limits.h"
#include "io/shot_take.h"

namespace kao {

namespace {

KeyInterpolation read_interpolation(const JsonField& f) {
    const std::string expectation = "\"hold\", \"linear\", \"smooth\" or \"curve\"";
    const std::string v = f.string(expectation);
    if (v == "hold") return KeyInterpolation::Hold;
    if (v == "linear") return KeyInterpolation::Linear;
    if (v == "smooth") return KeyInterpolation::Smooth;
    if (v == "curve") return KeyInterpolation::Curve;
    f.expected(expectation);
}

// Each item of a list of keys: an object with `known` keys and a "frame" that increases along
// the list; `read(item, frame)` reads the rest.
template <class Read>
void for_each_key(const JsonField& list, const std::string& what, std::initializer_list<const char*> known,
                  const Read& read) {
    const size_t n = list.expect_array("a list of " + what);
    double previous = 0;
    for (size_t k = 0; k < n; ++k) {
        const JsonField item = list.at(k);
        item.expect_object(known, what);
        const JsonField f = item.required("frame", "the key's frame");
        const double frame = f.number("a frame number");
        if (k > 0 && frame <= previous)
            f.fail("keys out of order: frame " + std::to_string(frame) + " after frame " + std::to_string(previous));
        previous = frame;
        read(item, frame);
    }
}

void read_keys(const JsonField& keys, FaceAnimation& a, const std::filesystem::path& folder) {
    std::map<std::string, WeightChannel> channels;
    for_each_key(keys, "keys {frame, weights, interpolation}", {"frame", "weights", "interpolation"},
                 [&](const JsonField& key, double frame) {
                     const KeyInterpolation interp = key.has("interpolation") ? read_interpolation(key.at("interpolation"))
                                                                              : KeyInterpolation::Smooth;
                     const JsonField weights = key.required("weights", "the expressions' weights {name: weight}");
                     if (!weights.value().is_object()) weights.expected("an object of expression names to weights");
                     for (const auto& item : weights.value().items()) {
                         const JsonField w = weights.at(item.key());
                         need_expression(a, item.key(), folder, w);
                         WeightChannel& c = channels[item.key()];
                         c.expression = item.key();
                         c.keys.push_back({frame, w.number("a weight"), interp});
                     }
                 });
    for (auto& [name, c] : channels) a.channels.push_back(std::move(c));
}

void read_speech(const JsonField& speech, FaceAnimation& a, const std::filesystem::path& folder) {
    for_each_key(speech, "visemes {frame, viseme}", {"frame", "viseme"}, [&](const JsonField& v, double frame) {
        const JsonField name = v.required("viseme", "the viseme");
        const std::string s = name.string("a viseme");
        const auto e = viseme_expression(s);
        if (!e) name.fail("unknown viseme \"" + s + "\" (the table: " + quoted_list(viseme_names()) + ")");
        if (!e->empty()) need_expression(a, *e, folder, name);
        a.speech.push_back({frame, s});
    });
}

void read_gaze(const JsonField& gaze, FaceAnimation& a) {
    for_each_key(gaze, "gaze keys {frame, target}", {"frame", "target"}, [&](const JsonField& g, double frame) {
        const std::string expectation = "\"camera\" or a world point [x, y, z]";
        const JsonField t = g.required("target", expectation);
        GazeKey key;
        key.frame = frame;
        if (t.value().is_string()) {
            if (t.string("\"camera\"") != "camera") t.expected(expectation);
        } else {
            key.at_camera = false;
            key.point = t.vec3(expectation);
        }
        a.gaze.push_back(key);
    });
}

}  // namespace

void need_expression(FaceAnimation& a, const std::string& name, const std::filesystem::path& folder, const JsonField& at) {
    if (a.expressions.count(name)) return;
    if (folder.empty()) at.fail("expression \"" + name + "\" but the face has no \"expressions\" folder");
    if (a.expressions.size() >= size_t(kMaxExpressionsPerFace))
        at.fail("expression \"" + name + "\": a face's animation may name at most " +
                std::to_string(kMaxExpressionsPerFace) + " expressions");
    const std::filesystem::path p = folder / (name + ".json");
    if (!std::filesystem::exists(p)) at.fail("unknown expression \"" + name + "\": no " + p.string());
    std::vector<std::string> warnings;
    a.expressions.emplace(name, load_expression_file(p.string(), &warnings));
    for (const std::string& w : warnings) warn({p.string(), "", w});
}

std::shared_ptr<const FaceAnimation> read_face_animation(const JsonField& face, const Shot& shot) {
    if (!face.has("keys") && !face.has("speech") && !face.has("gaze") && !face.has("take")) return nullptr;
    const std::filesystem::path shot_dir = std::filesystem::path(shot.path).parent_path();
    auto a = std::make_shared<FaceAnimation>();
    std::filesystem::path folder;
    if (face.has("expressions")) {
        const std::filesystem::path rel = face.at("expressions").string("the expression library folder");
        folder = rel.is_absolute() ? rel : shot_dir / rel;
        if (!std::filesystem::is_directory(folder)) face.at("expressions").fail("no folder " + folder.string());
    }
    if (face.has("keys")) read_keys(face.at("keys"), *a, folder);
    if (face.has("speech")) read_speech(face.at("speech"), *a, folder);
    if (face.has("gaze")) read_gaze(face.at("gaze"), *a);
    if (face.has("take")) a->take = read_shot_take(face.at("take"), shot, *a, folder);
    return a;
}

}  // namespace kao
