// Face file reading and validation.
#include "io/face_file.h"
#include "io/face_texture.h"
#include "io/image_input.h"
#include "base/error.h"
#include "face/landmarks.h"
#include "io/json_document.h"
#include <filesystem>

namespace kao {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> landmark_names() {
    std::vector<std::string> names;
    for (const Landmark& l : landmark_table()) names.push_back(l.name);
    return names;
}

std::string photo_image(const JsonField& f, const std::string& face_path, FacePhoto& photo) {
    const JsonField img = f.required("image", "the photo's image file");
    const std::string rel = img.string("an image path");
    const fs::path path = fs::path(rel).is_absolute() ? fs::path(rel) : fs::path(face_path).parent_path() / rel;
    const ImageHeaderSize size = image_header_size(path.string());
    if (!size.error.empty()) img.fail("cannot read the photo \"" + path.string() + "\": " + size.error);
    photo.width = size.width;
    photo.height = size.height;
    return path.string();
}

PhotoCalibration read_calibration(const JsonField& f) {
    f.expect_object({"units_per_pixel", "origin_px"}, "a calibration {units_per_pixel, origin_px}");
    PhotoCalibration c;
    c.units_per_pixel = f.required("units_per_pixel", "world units per pixel").positive_number();
    const JsonField o = f.required("origin_px", "the pixel [x, y] of the world origin");
    o.expect_array("a pixel [x, y]", 2);
    c.origin_px = Vec2d(o.at(size_t(0)).number("a number"), o.at(size_t(1)).number("a number"));
    return c;
}

void read_points(const JsonField& f, bool front, ShownSide shows, FacePoints required, FacePhoto& photo) {
    if (!f.value().is_object()) f.expected("an object of landmark names to pixels [x, y]");
    const std::string which = front ? "front" : "side";
    for (const auto& item : f.value().items()) {
        const JsonField p = f.at(item.key());
        const auto l = find_landmark(item.key());
        if (!l) {
            const std::string near = closest_name(item.key(), landmark_names());
            p.fail("unknown landmark \"" + item.key() + "\"" +
                   (near.empty() ? std::string(" (see the landmark table in the README)") : " (did you mean \"" + near + "\"?)"));
        }
        if (!entered_on(*l, front, shows))
            p.fail("landmark \"" + l->name + "\" is not entered on the " + which + " photo" +
                   (front ? "" : shows == ShownSide::Right ? " (it shows the subject's right side)" : " (it shows the subject's left side)"));
        p.expect_array("a pixel [x, y]", 2);
        const Vec2d px(p.at(size_t(0)).number("a number"), p.at(size_t(1)).number("a number"));
        if (px.x < 0 || px.y < 0 || px.x > photo.width || px.y > photo.height)
            p.fail("landmark \"" + l->name + "\" at [" + std::to_string(px.x) + ", " + std::to_string(px.y) +
                   "] is outside the " + which + " photo (" + std::to_string(photo.width) + "x" +
                   std::to_string(photo.height) + ")");
        photo.points[l->name] = px;
    }
    if (required == FacePoints::AsPlaced) return;
    for (const Landmark& l : landmark_table())
        if (entered_on(l, front, shows) && !photo.points.count(l.name))
            f.fail("missing landmark \"" + l.name + "\" (" + l.description + ")");
}

FacePhoto read_photo(const JsonField& f, const std::string& face_path, bool front, FacePoints required,
                     ShownSide& shows) {
    if (front)
        f.expect_object({"image", "color_space", "calibration", "points"}, "the front photo");
    else
        f.expect_object({"image", "color_space", "shows", "calibration", "points"}, "the side photo");
    FacePhoto photo;
    photo.image = photo_image(f, face_path, photo);
    photo.color_space = f.has("color_space") ? f.at("color_space").string("a colour space name") : "sRGB";
    if (!front) {
        const JsonField s = f.required("shows", "which side of the subject the photo shows");
        const std::string v = s.string("\"right\" or \"left\"");
        if (v != "right" && v != "left") s.expected("\"right\" or \"left\"");
        shows = v == "right" ? ShownSide::Right : ShownSide::Left;
    }
    if (f.has("calibration")) photo.calibration = read_calibration(f.at("calibration"));
    read_points(f.required("points", "the feature points entered on this photo"), front, shows, required, photo);
    return photo;
}

// On the front photo the subject's left is on the image's right: a pair the other way round means
// the names were swapped.
void check_sides(const JsonField& points, const FacePhoto& front) {
    for (const auto& [name, px] : front.points) {
        const auto l = find_landmark(name);
        if (l->side != Side::Left) continue;
        const auto r = front.points.find(mirror_landmark(name));
        if (r != front.points.end() && px.x < r->second.x)
            points.at(name).fail("landmark \"" + name + "\" is left of \"" + r->first +
                                 "\" on the front photo, but the subject's left side is on the image's right "
                                 "(left and right swapped?)");
    }
}

// An optional number at `key`, within [lo, hi].
void read_number(const JsonField& f, const char* key, double lo, double hi, double& out) {
    if (!f.has(key)) return;
    const JsonField v = f.at(key);
    const double x = v.number("a number");
    if (x < lo || x > hi) v.expected("a number from " + std::to_string(lo) + " to " + std::to_string(hi));
    out = x;
}

// A control point index [i, j] of a grid.
std::pair<int, int> read_control(const JsonField& f) {
    f.expect_array("a control point index [i, j]", 2);
    return {f.at(size_t(0)).integer_in(0, 100000, "a control point index i >= 0"),
            f.at(size_t(1)).integer_in(1, 100000, "a control point row j >= 1 (row 0 is the crown's pole)")};
}

void read_eyes(const JsonField& e, FaceParameters& p) {
    e.expect_object({"radius_per_eye_width", "depth_per_radius", "model_radius_cm", "upper_lid_deg", "lower_lid_deg",
                     "lid_tuck"},
                    "the eye parameters");
    read_number(e, "radius_per_eye_width", 0.2, 0.8, p.eyes.radius_per_eye_width);
    read_number(e, "depth_per_radius", 0.0, 2.0, p.eyes.depth_per_radius);
    read_number(e, "model_radius_cm", 0.8, 1.8, p.eyes.model_radius_cm);
    read_number(e, "upper_lid_deg", -30, 60, p.lids.upper_deg);
    read_number(e, "lower_lid_deg", -30, 40, p.lids.lower_deg);
    read_number(e, "lid_tuck", 0, 0.5, p.lids.tuck);
}

void read_mouth_and_teeth(const JsonField& root, FaceParameters& p) {
    if (root.has("mouth")) {
        const JsonField m = root.at("mouth");
        m.expect_object({"lips_part_deg", "lip_tuck"}, "the mouth parameters");
        read_number(m, "lips_part_deg", 0, 30, p.mouth.lips_part_deg);
        read_number(m, "lip_tuck", 0, 0.5, p.mouth.tuck);
    }
    if (!root.has("teeth")) return;
    const JsonField t = root.at("teeth");
    t.expect_object({"enabled", "depth", "lip_gap", "arch_width", "arch_depth", "height", "thickness"},
                    "the teeth parameters");
    if (t.has("enabled")) p.teeth.enabled = t.at("enabled").boolean("true or false");
    read_number(t, "depth", 0.02, 1.0, p.teeth.depth);
    read_number(t, "lip_gap", 0.0, 0.2, p.teeth.lip_gap);
    read_number(t, "arch_width", 0.3, 2.0, p.teeth.arch_width);
    read_number(t, "arch_depth", 0.1, 2.0, p.teeth.arch_depth);
    read_number(t, "height", 0.05, 0.6, p.teeth.height);
    read_number(t, "thickness", 0.02, 0.5, p.teeth.thickness);
}

// A list of {control: [i, j], <value_key>: [...]} at `key`: each control point and its value.
template <class Read>
void read_control_list(const JsonField& root, const char* key, const char* value_key, const std::string& what,
                       const Read& read) {
    if (!root.has(key)) return;
    const JsonField list = root.at(key);
    const size_t n = list.expect_array("a list of " + what);
    for (size_t k = 0; k < n; ++k) {
        const JsonField item = list.at(k);
        item.expect_object({"control", value_key}, what);
        read(read_control(item.required("control", "the control point [i, j]")),
             item.required(value_key, std::string("the ") + value_key));
    }
}

void read_parameters(const JsonField& root, FaceParameters& p) {
    if (root.has("eyes")) read_eyes(root.at("eyes"), p);
    read_mouth_and_teeth(root, p);
    if (root.has("texture")) p.texture = read_face_texture(root.at("texture"));
    if (root.has("head_model")) {
        const JsonField h = root.at("head_model");
        h.expect_object({"outline"}, "the head model's choices {outline}");
        if (h.has("outline")) p.head_outline = h.at("outline").boolean("true (fit the photos' outlines) or false");
    }
    read_control_list(root, "global_offsets", "offset_xz", "{control: [i, j], offset_xz: [dx, dz]}",
                      [&](std::pair<int, int> ij, const JsonField& o) {
                          o.expect_array("an offset [dx, dz]", 2);
                          p.global_offsets[ij] = Vec2d(o.at(size_t(0)).number("a number"), o.at(size_t(1)).number("a number"));
                      });
    read_control_list(root, "local_corrections", "offset", "{control: [i, j], offset: [dx, dy, dz]}",
                      [&](std::pair<int, int> ij, const JsonField& o) {
                          p.local_corrections[ij] = o.vec3("a displacement [dx, dy, dz]");
                      });
}

}  // namespace

bool entered_on(const Landmark& l, bool front, ShownSide shows) {
    if (front) return l.on_front;
    return l.on_side && (l.side == Side::Medial || (l.side == Side::Right) == (shows == ShownSide::Right));
}

FaceDescription load_face_file(const std::string& path) {
    return read_face_file(read_text_file(path, "face file"), path);
}

FaceDescription read_face_file(const std::string& text, const std::string& path, FacePoints points) {
    const JsonDocument doc(text, path);
    const JsonField root = doc.root();
    if (root.value().is_object() && root.has("kao_shot") && !root.has("kao_face"))
        throw InputError(path, "", "this is a shot file (it has \"kao_shot\"); expected a face file (\"kao_face\"): "
                                   "kao render and kao check take shots");
    root.expect_object({"kao_face", "name", "photos", "eyes", "mouth", "teeth", "texture", "head_model",
                        "global_offsets", "local_corrections"},
                       "a face file object");
    const JsonField version = root.required("kao_face", "the face file version");
    if (version.integer("the face file version 1") != 1) version.expected("the face file version 1");
    FaceDescription face;
    face.path = path;
    face.name = root.has("name") ? root.at("name").string("a name") : fs::path(path).stem().string();
    const JsonField photos = root.required("photos", "the front and side photos");
    photos.expect_object({"front", "side"}, "the photos {front, side}");
    ShownSide shows = ShownSide::Right;
    // The side photo first: which side it shows is part of checking its points.
    face.photos.side = read_photo(photos.required("side", "the side photo"), path, false, points, shows);
    face.photos.shows = shows;
    const JsonField front = photos.required("front", "the front photo");
    face.photos.front = read_photo(front, path, true, points, shows);
    check_sides(front.at("points"), face.photos.front);
    read_parameters(root, face.params);
    return face;
}

}  // namespace kao
