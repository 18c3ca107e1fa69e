// Shot file reading: the shot format's sections (format, fps, frames, output, render, surfaces,
// camera, lights: io/light_file), read from a validated JSON document (io/json_document.h).
#include "io/shot_file.h"
#include "io/color_config.h"
#include "io/decoded_photos.h"
#include "io/face_animation_file.h"
#include "io/face_file.h"
#include "io/file_hash.h"
#include "io/face_from_file.h"
#include "base/error.h"
#include "base/warnings.h"
#include "io/aov_channels.h"
#include "io/exr_writer.h"
#include "io/frame_pattern.h"
#include "io/json_document.h"
#include "io/light_file.h"
#include "io/matchmove_camera.h"
#include "io/prop_file.h"
#include "io/shot_transform.h"
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

namespace kao {

namespace {

// ---------------------------------------------------------------------------------------------
// Shot sections

void read_version(const JsonField& root) {
    const std::string expectation = "1 (the shot file version this kao reads)";
    const JsonField version = root.required("kao_shot", expectation);
    if (version.number(expectation) != kShotFileVersion) version.expected(expectation);
}

constexpr double kMinPixelAspect = 0.25, kMaxPixelAspect = 4.0;

Format read_format(const JsonField& f) {
    const std::string side = "a positive integer up to " + std::to_string(kMaxImageSide);
    f.expect_object({"width", "height", "pixel_aspect"}, "an object {width, height, pixel_aspect}");
    Format format;
    format.width = f.required("width", side).integer_in(1, kMaxImageSide, side);
    format.height = f.required("height", side).integer_in(1, kMaxImageSide, side);
    // Anamorphic squeezes are 1.33 to 2; a wild value would stretch the film to billions of
    // pixels' worth of work (issue 16: 9.2e18 grew a 64x36 render to 24 GB).
    if (f.has("pixel_aspect"))
        format.pixel_aspect = f.at("pixel_aspect").number_in(kMinPixelAspect, kMaxPixelAspect, "a pixel aspect ratio from 0.25 to 4");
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

FrameRate read_fps(const JsonField& f) {
    constexpr long long kMaxInt = std::numeric_limits<int>::max();
    FrameRate rate;
    if (f.value().is_string()) {
        if (!parse_rate_text(f.value().get<std::string>(), rate)) f.expected(kFrameRate);
    } else if (f.value().is_array()) {
        f.expect_array(kFrameRate, 2);
        rate.numerator = f.at(size_t(0)).integer_in(1, kMaxInt, "a positive integer");
        rate.denominator = f.at(size_t(1)).integer_in(1, kMaxInt, "a positive integer");
    } else {
        rate.numerator = f.integer_in(1, kMaxInt, kFrameRate);
    }
    return rate;
}

void read_frames(const JsonField& f, Shot& shot) {
    constexpr long long kMaxFrame = 100000000;
    const std::string expectation = "[start, end] with integers start <= end";
    f.expect_array(expectation, 2);
    shot.frame_start = f.at(size_t(0)).integer_in(-kMaxFrame, kMaxFrame, "an integer frame");
    shot.frame_end = f.at(size_t(1)).integer_in(-kMaxFrame, kMaxFrame, "an integer frame");
    if (shot.frame_start > shot.frame_end) f.expected(expectation);
    if (shot.frame_end - shot.frame_start + 1 > kMaxShotFrames)
        f.expected("a range of at most " + std::to_string(kMaxShotFrames) + " frames, got " +
                   std::to_string(shot.frame_end - shot.frame_start + 1));
}

// The output pattern, relative paths taken from the shot file's folder.
std::string read_output(const JsonField& root, const std::string& shot_path) {
    const std::filesystem::path shot(shot_path);
    std::filesystem::path out = shot.stem().string() + ".####.exr";
    if (root.has("output")) {
        const JsonField f = root.at("output");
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

// "aovs": the AOV names (io/aov_channels.h), each at most once; the list replaces the default (Z).
AovSelection read_aovs(const JsonField& f) {
    const std::vector<std::string> names = aov_names();
    const std::string choices = "one of " + quoted_list(names);
    const size_t n = f.expect_array("an array of AOV names (" + quoted_list(names) + ")");
    AovSelection selection;
    for (const AovChannels& aov : aov_channels()) selection.*aov.selected = false;
    for (size_t i = 0; i < n; ++i) {
        const JsonField e = f.at(i);
        const std::string name = e.string("an AOV name, " + choices);
        const auto aov = std::find_if(aov_channels().begin(), aov_channels().end(),
                                      [&](const AovChannels& a) { return name == a.name; });
        if (aov == aov_channels().end()) {
            const std::string near = closest_name(name, names);
            e.fail("unknown AOV \"" + name + "\"" + (near.empty() ? std::string() : " (did you mean \"" + near + "\"?)") +
                   ": expected " + choices);
        }
        if (selection.*aov->selected) e.fail("AOV \"" + name + "\" is listed twice");
        selection.*aov->selected = true;
    }
    return selection;
}

// Motion blur: the shutter as a fraction of a frame (0.5 = 180 degrees), centred on the frame
// or opening on it, and the time steps the scene is evaluated at over it.
MotionBlur read_motion_blur(const JsonField& f) {
    f.expect_object({"shutter", "position", "steps"}, "an object {shutter, position, steps}");
    MotionBlur m;
    if (f.has("shutter"))
        m.shutter = f.at("shutter").number_in(0.0, 1.0, "a shutter from 0 (closed: no blur) to 1 frame (0.5 = 180 degrees)");
    if (f.has("position")) {
        const JsonField p = f.at("position");
        const std::string expectation = "\"centered\" (on the frame) or \"open\" (opening on the frame)";
        const std::string position = p.string(expectation);
        if (position != "centered" && position != "open") p.expected(expectation);
        m.centered = position == "centered";
    }
    if (f.has("steps")) m.steps = f.at("steps").integer_in(2, 16, "a number of time steps from 2 to 16");
    return m;
}

RenderSettings read_render(const JsonField& f) {
    const std::string samples = "an integer from 1 to " + std::to_string(kMaxSamples);
    f.expect_object({"samples", "dicing_rate_px", "offscreen_dicing_scale", "compression", "filter_width_px", "aovs",
                     "overscan_percent", "motion_blur"},
                    "an object of render settings");
    RenderSettings s;
    if (f.has("samples")) s.samples = f.at("samples").integer_in(1, kMaxSamples, samples);
    // A rate of 0.001 px asked every patch for 256 x 256 quads: billions of triangles.
    if (f.has("dicing_rate_px"))
        s.dicing_rate_px = f.at("dicing_rate_px").number_in(kMinDicingRatePx, std::numeric_limits<double>::max(),
                                                            "a triangle edge length of at least 0.25 pixels");
    if (f.has("offscreen_dicing_scale"))
        s.offscreen_dicing_scale = f.at("offscreen_dicing_scale").number_in(
            kMinOffscreenDicingScale, kMaxOffscreenDicingScale, "a scale from 1 to 1000 (offscreen dicing is coarser)");
    if (f.has("filter_width_px"))
        s.filter_width_px = f.at("filter_width_px").number_in(0.01, kMaxFilterWidthPx, "a filter width from 0.01 to 16 pixels");
    if (f.has("compression")) {
        const JsonField c = f.at("compression");
        const std::string name = c.string("an EXR compression name like \"zip\"");
        try {
            s.compression = parse_exr_compression(name, "");
        } catch (const InputError& e) {
            c.fail(e.what());
        }
    }
    if (f.has("aovs")) s.aovs = read_aovs(f.at("aovs"));
    if (f.has("overscan_percent"))
        s.overscan_percent = f.at("overscan_percent").number_in(0, 50, "a percentage from 0 to 50 (per side)");
    if (f.has("motion_blur")) s.motion_blur = read_motion_blur(f.at("motion_blur"));
    return s;
}

// ---------------------------------------------------------------------------------------------
// Surfaces

Vec3d control_point(const JsonField& f) { return f.vec3("a point [x, y, z] of 3 numbers"); }

BiquarticPatch read_patch(const JsonField& f, int degree) {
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

Surface read_surface(const JsonField& f) {
    f.expect_object({"name", "degree", "patches", "transform", "albedo", "specular", "roughness", "shadow_catcher"},
                    "a surface object");
    Surface s;
    if (f.has("name")) s.name = f.at("name").string("a name string");
    const std::string degree_expectation = "3 (bicubic, 16 points a patch) or 4 (biquartic, 25 points)";
    const int degree = f.required("degree", degree_expectation).integer_in(3, 4, degree_expectation);
    const JsonField patches = f.required("patches", "an array of patches");
    if (patches.expect_array("an array of at least one patch") == 0)
        patches.expected("an array of at least one patch");
    for (size_t i = 0; i < patches.value().size(); ++i)
        s.patches.push_back(read_patch(patches.at(i), degree));
    if (f.has("transform")) s.transform = read_shot_transform(f.at("transform"));
    if (f.has("albedo")) s.material.albedo = f.at("albedo").unit_color();
    if (f.has("specular")) s.material.specular = f.at("specular").number_in(0.0, 1.0, "a reflectance from 0 to 1 (0.04 for most props)");
    if (f.has("roughness")) s.material.roughness = f.at("roughness").number_in(0.0, 1.0, "a roughness from 0 (mirror) to 1");
    if (f.has("shadow_catcher")) s.material.shadow_catcher = f.at("shadow_catcher").boolean("true or false");
    return s;
}

std::vector<Surface> read_surfaces(const JsonField& f) {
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

AimedKey read_camera_key(const JsonField& f) {
    f.expect_object({"frame", "position", "look_at", "rotation_deg", "roll_deg", "focal_mm"},
                    "a camera key object");
    AimedKey k{};
    k.key.frame = f.required("frame", "a frame number").number("a frame number");
    k.key.position = f.required("position", "a point [x, y, z]").vec3("a point [x, y, z]");
    if (f.has("focal_mm")) k.key.focal_mm = f.at("focal_mm").positive_number();
    const bool by_look_at = f.has("look_at"), by_rotation = f.has("rotation_deg");
    if (by_look_at && by_rotation)
        f.at("rotation_deg").fail("expected either \"look_at\" or \"rotation_deg\", not both");
    if (!by_look_at && !by_rotation)
        f.fail("missing required key \"look_at\" or \"rotation_deg\" (expected the camera's aim)");
    if (by_rotation && f.has("roll_deg"))
        f.at("roll_deg")
            .fail("expected no \"roll_deg\" on a key aimed by \"rotation_deg\" (roll goes with \"look_at\")");
    if (by_look_at) {
        k.key.look_at = f.at("look_at").vec3("a point [x, y, z]");
        if (f.has("roll_deg")) k.key.roll_deg = f.at("roll_deg").number("an angle in degrees");
        k.aim = CameraPath::Aim::LookAt;
        k.aim_name = "look_at";
    } else {
        k.key.rotation_deg = f.at("rotation_deg").vec3("angles [x, y, z] in degrees");
        k.aim = CameraPath::Aim::Rotation;
        k.aim_name = "rotation_deg";
    }
    return k;
}

CameraPath read_camera(const JsonField& f, const Shot& shot) {
    if (names_camera_file(f)) return read_camera_file(f, shot);  // a match-move's glTF or .chan
    f.expect_object({"filmback_mm", "keys"}, "a camera object {filmback_mm, keys}");
    double filmback_w = 36, filmback_h = 24;
    if (f.has("filmback_mm")) {
        const JsonField fb = f.at("filmback_mm");
        fb.expect_array("a filmback [width, height] in mm", 2);
        filmback_w = fb.at(size_t(0)).positive_number();
        filmback_h = fb.at(size_t(1)).positive_number();
    }
    const JsonField keys = f.required("keys", "an array of at least one camera key");
    if (keys.expect_array("an array of at least one camera key") == 0)
        keys.expected("an array of at least one camera key");
    std::vector<CameraKey> path;
    AimedKey first{};
    for (size_t i = 0; i < keys.value().size(); ++i) {
        const JsonField key = keys.at(i);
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
// Colour and faces

// The shot's colour config and working space, checked now: the config must load and have the
// working space.
ColorSettings read_color(const JsonField& f, const std::string& shot_path) {
    f.expect_object({"config", "working_space"}, "the colour settings {config, working_space}");
    ColorSettings c;
    if (f.has("config")) {
        const std::filesystem::path rel = f.at("config").string("an OCIO config path");
        c.config = (rel.is_absolute() ? rel : std::filesystem::path(shot_path).parent_path() / rel).string();
        try {
            ColorConfig::shared(c.config);
        } catch (const InputError& e) {
            f.at("config").fail(e.what());
        }
    }
    if (f.has("working_space")) {
        c.working_space = f.at("working_space").string("a colour space of the config");
        const ColorConfig& probe = *ColorConfig::shared(c.config.empty() ? ColorConfig::default_path() : c.config);
        if (!probe.has_color_space(c.working_space))
            f.at("working_space").fail("no colour space \"" + c.working_space + "\" in " + probe.path() + " (it has " +
                                       quoted_list(probe.color_spaces()) + ")");
    }
    return c;
}

// Faces placed in the shot: a face file (relative to the shot file), read and reconstructed
// [S4.3] here so that every problem is found before rendering starts.
std::vector<FaceInstance> read_faces(const JsonField& f, const Shot& shot, DecodedPhotos& photos) {
    const std::string& shot_path = shot.path;
    const std::string expectation = "an array of faces {id, face, transform}";
    f.expect_array(expectation);
    std::vector<FaceInstance> faces;
    for (size_t i = 0; i < f.value().size(); ++i) {
        const JsonField e = f.at(i);
        e.expect_object({"id", "face", "transform", "skin", "expressions", "keys", "speech", "gaze", "take"},
                        "a face {id, face, transform, skin, expressions, keys, speech, gaze, take}");
        const std::string id = e.has("id") ? e.at("id").string("a face id") : "face" + std::to_string(i);
        const std::string rel = e.required("face", "the face file (face.json)").string("a face file path");
        const std::filesystem::path p = std::filesystem::path(rel).is_absolute()
                                            ? std::filesystem::path(rel)
                                            : std::filesystem::path(shot_path).parent_path() / rel;
        const WarningFaceScope about(id);
        FaceInstance fi = load_face_instance(p.string(), id, photos);
        if (e.has("transform")) fi.transform = read_shot_transform(e.at("transform"));
        if (e.has("skin")) {
            const JsonField k = e.at("skin");
            const std::string mode = k.string("\"lit\" or \"photo\"");
            if (mode != "lit" && mode != "photo") k.expected("\"lit\" (the photo as albedo under the lights) or \"photo\" (as photographed, unlit)");
            fi.skin = mode == "photo" ? SkinShading::Photo : SkinShading::Lit;
        }
        fi.animation = read_face_animation(e, shot);
        faces.push_back(std::move(fi));
    }
    return faces;
}

Shot read_shot(const JsonField& root, const std::string& path, DecodedPhotos& photos) {
    const std::string top_level = "a JSON object at the top level";
    if (!root.value().is_object()) root.expected(top_level);
    if (root.has("kao_face") && !root.has("kao_shot"))
        throw InputError(path, "", "this is a face file (it has \"kao_face\"); expected a shot file (\"kao_shot\"): "
                                   "kao build, edit, export and expression take faces, and a shot names one in faces[].face");
    read_version(root);  // first: a newer file's new keys are not "unknown key" mistakes
    root.expect_object(
        {"kao_shot", "format", "fps", "frames", "output", "render", "surfaces", "faces", "props", "camera", "light", "lights", "sky", "color", "timecode"},
        top_level);
    Shot shot;
    shot.path = path;
    shot.format = read_format(root.required("format", "an object {width, height, pixel_aspect}"));
    shot.rate = read_fps(root.required("fps", kFrameRate));
    read_frames(root.required("frames", "[start, end]"), shot);
    shot.output = read_output(root, path);
    if (root.has("render")) shot.settings = read_render(root.at("render"));
    check_frame_pixels(shot.format, shot.settings.overscan_percent, path, "/format");
    if (root.has("timecode")) {
        const JsonField t = root.at("timecode");
        Timecode tc;
        const std::string text = t.string("a timecode \"HH:MM:SS:FF\" (\";\" before the frames for drop-frame)");
        if (!parse_timecode(text, shot.rate, tc))
            t.expected(std::string("a timecode \"HH:MM:SS:FF\" at ") + std::to_string(shot.rate.fps()) +
                       " fps (\";\" before the frames for drop-frame, at 29.97 and 59.94 only)");
        shot.timecode = tc;
    }
    if (root.has("faces")) shot.faces = read_faces(root.at("faces"), shot, photos);  // takes need the clock above
    if (!root.has("surfaces") && shot.faces.empty() && !root.has("props"))
        root.fail("missing required key \"surfaces\" (expected an array of at least one surface, or faces or props)");
    if (root.has("surfaces")) shot.surfaces = read_surfaces(root.at("surfaces"));
    shot.camera = read_camera(root.required("camera", "a camera object {filmback_mm, keys}"), shot);
    if (root.has("color")) shot.color = read_color(root.at("color"), path);
    if (root.has("props")) shot.props = read_props(root.at("props"), shot);  // after the colour settings too
    shot.lights = read_shot_lights(root, shot);  // after the colour settings: it checks colour spaces
    return shot;
}

}  // namespace

FaceInstance load_face_instance(const std::string& face_path, const std::string& id, DecodedPhotos& photos) {
    FaceInstance face(id, face_from_file(face_path, photos));
    for (const std::string& w : face.face->warnings) warn({face_path, "", w, id});  // as kao build says them
    return face;
}

Shot load_shot(const std::string& path, DecodedPhotos& photos) {
    const std::string bytes = read_text_file(path, "shot file");
    const JsonDocument document(bytes, path);
    Shot shot = read_shot(document.root(), path, photos);
    shot.hash = bytes_hash(bytes);
    return shot;
}

Shot load_shot(const std::string& path) {
    DecodedPhotos photos;
    return load_shot(path, photos);
}

}  // namespace kao
