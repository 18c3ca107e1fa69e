// A shot face's take: the file read (io/capture_take_file, io/gltf_take), placed on the shot's
// clock, checked to cover the shot's frames and shutter, its curves bound to expressions.
#include "io/shot_take.h"
#include "base/error.h"
#include "io/capture_take_file.h"
#include "io/face_animation_file.h"
#include "io/gltf_take.h"
#include "scene/timecode.h"
#include <cstdio>
#include <limits>

namespace kao {

namespace {

std::filesystem::path beside_shot(const JsonField& f, const Shot& shot, const std::string& what) {
    const std::filesystem::path rel = f.string(what);
    return rel.is_absolute() ? rel : std::filesystem::path(shot.path).parent_path() / rel;
}

// The take's frame rate: an integer or [numerator, denominator]; default the shot's.
FrameRate take_rate(const JsonField& take, const Shot& shot) {
    if (!take.has("fps")) return shot.rate;
    const JsonField f = take.at("fps");
    constexpr long long kMaxInt = std::numeric_limits<int>::max();
    FrameRate rate;
    if (f.value().is_array()) {
        f.expect_array("a frame rate [numerator, denominator]", 2);
        rate.numerator = f.at(size_t(0)).integer_in(1, kMaxInt, "a positive integer");
        rate.denominator = f.at(size_t(1)).integer_in(1, kMaxInt, "a positive integer");
    } else {
        rate.numerator = f.integer_in(1, kMaxInt, "a frame rate: a positive integer like 60 or [60000, 1001]");
    }
    return rate;
}

GltfTakeChoice animation_choice(const JsonField& take) {
    GltfTakeChoice c;
    if (!take.has("animation")) return c;
    const JsonField a = take.at("animation");
    c.given = true;
    if (a.value().is_string()) {
        c.by_name = true;
        c.name = a.string("an animation name");
    } else {
        c.index = a.integer_in(0, std::numeric_limits<int>::max(), "an animation index or name");
    }
    return c;
}

// The shot frames' span the take must cover: first to last frame with the shutter around them.
void needed_frames(const Shot& shot, double& first, double& last) {
    const MotionBlur& m = shot.settings.motion_blur;
    const double before = m.shutter > 0 && m.centered ? m.shutter / 2 : 0;
    const double after = m.shutter > 0 ? (m.centered ? m.shutter / 2 : m.shutter) : 0;
    first = shot.frame_start - before;
    last = shot.frame_end + after;
}

std::string seconds_text(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4gs", s);
    return buf;
}

std::string fps_text(const FrameRate& r) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", r.fps());
    return buf;
}

// Both ranges named: timecodes for a CSV take (the take's at its rate, the shot's at the shot's),
// seconds from the first frame for a glTF one.
std::string ranges(const ShotTake& t, const Shot& shot, const FrameRate& rate, double first, double last) {
    const CaptureTake& take = *t.take;
    if (take.clock == CaptureTake::Clock::ShotStart)
        return "the take covers " + seconds_text(take.start()) + " to " + seconds_text(take.end()) +
               " from the shot's first frame, the shot's frames need " + seconds_text(t.seconds_at(first) - t.origin_seconds) +
               " to " + seconds_text(t.seconds_at(last) - t.origin_seconds);
    const bool drop = shot.timecode && shot.timecode->drop_frame;
    auto at = [](const FrameRate& r) { return " (at " + fps_text(r) + " fps)"; };
    return "the take covers " + timecode_text_at(take.start(), rate, drop) + " to " + timecode_text_at(take.end(), rate, drop) +
           at(rate) + ", the shot's frames " + std::to_string(shot.frame_start) + "-" + std::to_string(shot.frame_end) +
           " with the shutter need " + timecode_text_at(t.seconds_at(first), shot.rate, drop) + " to " +
           timecode_text_at(t.seconds_at(last), shot.rate, drop) + at(shot.rate);
}

void check_coverage(const JsonField& take, const ShotTake& t, const Shot& shot, const FrameRate& rate) {
    double first = 0, last = 0;
    needed_frames(shot, first, last);
    constexpr double kSlack = 1e-6;  // seconds: rounding of the two clocks
    if (t.seconds_at(first) >= t.take->start() - kSlack && t.seconds_at(last) <= t.take->end() + kSlack) return;
    take.fail("the take does not cover the shot: " + ranges(t, shot, rate, first, last) +
              " (\"hold\": true holds its first and last sample)");
}

// Each recorded curve's expression arkit/<name>, loaded; tongueOut has no shape in kao.
void bind_curves(const JsonField& take, ShotTake& t, FaceAnimation& animation, const std::filesystem::path& folder) {
    for (size_t k = 0; k < kArkitShapeCount; ++k) {
        if (!t.take->has_curve[k] || arkit_shape_names()[k] == kArkitTongueOut) continue;
        if (folder.empty())
            take.fail("the take drives the expressions arkit/<name> but the face has no \"expressions\" folder");
        need_expression(animation, arkit_expression_name(k), folder, take);
        t.driven.push_back(k);
    }
}

}  // namespace

ShotTake read_shot_take(const JsonField& take, const Shot& shot, FaceAnimation& animation,
                        const std::filesystem::path& expressions) {
    take.expect_object({"file", "gltf", "fps", "animation", "hold"}, "a take {file, fps, hold} or {gltf, animation, hold}");
    const bool csv = take.has("file"), gltf = take.has("gltf");
    if (csv == gltf) take.fail("expected either \"file\" (a Live Link Face CSV) or \"gltf\" (a glTF animation), not " +
                               std::string(csv ? "both" : "neither"));
    if (csv && take.has("animation")) take.at("animation").fail("\"animation\" goes with a \"gltf\" take");
    if (gltf && take.has("fps")) take.at("fps").fail("\"fps\" goes with a CSV take (a glTF take's times are seconds)");
    const bool hold = take.has("hold") && take.at("hold").boolean("true (hold the first and last sample) or false");
    const FrameRate rate = take_rate(take, shot);
    ShotTake t;
    t.first_frame = shot.frame_start;
    t.shot_rate = shot.rate;
    const JsonField source = take.at(csv ? "file" : "gltf");
    const std::filesystem::path path = beside_shot(source, shot, csv ? "a Live Link Face CSV path" : "a glTF path");
    if (csv && !shot.timecode)
        take.fail("a Live Link Face take is matched by timecode: the shot needs a \"timecode\" (of its first frame)");
    try {
        t.take = std::make_shared<const CaptureTake>(csv ? load_capture_take_csv(path.string(), rate)
                                                         : load_gltf_take(path.string(), animation_choice(take)));
    } catch (const InputError& e) {
        source.fail(e.what());
    }
    t.origin_seconds = csv ? seconds_since_midnight(*shot.timecode, shot.rate) : 0.0;
    if (!hold) check_coverage(take, t, shot, rate);
    bind_curves(take, t, animation, expressions);
    return t;
}

}  // namespace kao
