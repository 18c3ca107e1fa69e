// Match-move cameras in shots: the shot file's camera object of a glTF or .chan file, turned into
// a CameraPath with the lens conventions of matchmove_camera.h.
#include "io/matchmove_camera.h"
#include "base/error.h"
#include "io/chan_file.h"
#include "io/gltf_camera.h"
#include <cmath>
#include <filesystem>
#include <sstream>

namespace kao {

namespace {

std::string number_text(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

// The format's display aspect: picture width / height, pixel aspect included.
double display_aspect(const Format& f) { return f.width * f.pixel_aspect / f.height; }

struct Filmback {
    double width = 36, height = 24;
};

// The shot's filmback_mm, or a 36 mm wide back of the format's aspect.
Filmback read_filmback(const JsonField& f, const Format& format) {
    Filmback back;
    back.height = back.width / display_aspect(format);
    if (f.has("filmback_mm")) {
        const JsonField fb = f.at("filmback_mm");
        fb.expect_array("a filmback [width, height] in mm", 2);
        back.width = fb.at(size_t(0)).positive_number();
        back.height = fb.at(size_t(1)).positive_number();
    }
    return back;
}

std::string file_path(const JsonField& f, const char* key, const Shot& shot) {
    const std::string rel = f.at(key).string("a file path");
    if (rel.empty()) f.at(key).expected("a file path");
    const std::filesystem::path p(rel);
    return (p.is_absolute() ? p : std::filesystem::path(shot.path).parent_path() / p).lexically_normal().string();
}

// A camera file's own mistake, told with the place in the shot that names the file as well, so
// the message leads from the file (its glTF pointer or line) back to the shot's "/camera/...".
template <class Read>
auto named_by_shot(const JsonField& names, Read&& read) {
    try {
        return read();
    } catch (const InputError& e) {
        throw InputError(e.file(), e.where(), e.problem() + " (the camera file of " + names.file() + ": " +
                                                  names.pointer() + ")");
    }
}

// ---------------------------------------------------------------------------------------------
// glTF

CameraPath read_gltf(const JsonField& f, const Shot& shot) {
    f.expect_object({"gltf", "node", "animation", "start_frame", "filmback_mm"},
                    "a glTF camera {gltf, node, animation, start_frame, filmback_mm}");
    GltfCameraRequest request;
    request.path = file_path(f, "gltf", shot);
    if (f.has("node")) request.node = f.at("node").string("the camera node's name");
    if (f.has("animation")) request.animation = f.at("animation").string("the animation's name");
    const Filmback back = read_filmback(f, shot.format);
    NodeCamera node;
    node.start_frame = f.has("start_frame") ? f.at("start_frame").number("a frame number") : shot.frame_start;
    node.rate = shot.rate;
    const JsonField names = f.at("gltf");
    GltfCamera camera = named_by_shot(names, [&] { return load_gltf_camera(request); });
    const double aspect = display_aspect(shot.format);
    if (camera.aspect_ratio > 0 && std::abs(camera.aspect_ratio / aspect - 1) > 0.01)
        named_by_shot(names, [&] {
            throw InputError(request.path, camera.lens_pointer + "/perspective/aspectRatio",
                             "the camera's aspect ratio is " + number_text(camera.aspect_ratio) + ", the shot's format (" +
                                 std::to_string(shot.format.width) + "x" + std::to_string(shot.format.height) +
                                 ", pixel aspect " + number_text(shot.format.pixel_aspect) + ") is " +
                                 number_text(aspect) + ": the match-move was solved for another picture");
        });
    node.focal_mm = focal_for_fov(camera.yfov_deg, back.width / aspect);
    node.chain = std::move(camera.chain);
    return CameraPath(std::move(node), back.width, back.height);
}

// ---------------------------------------------------------------------------------------------
// .chan

// The angle plus the whole turns that put it nearest `previous`: the same orientation, and no
// spin through 360 degrees between two lines that cross +-180.
double unwrapped(double deg, double previous) { return deg - 360.0 * std::round((deg - previous) / 360.0); }

CameraPath read_chan(const JsonField& f, const Shot& shot) {
    f.expect_object({"chan", "frame_offset", "focal_mm", "filmback_mm"},
                    "a .chan camera {chan, frame_offset, focal_mm, filmback_mm}");
    const std::string path = file_path(f, "chan", shot);
    const double offset = f.has("frame_offset") ? f.at("frame_offset").number("a number of frames") : 0.0;
    const Filmback back = read_filmback(f, shot.format);
    const JsonField names = f.at("chan");
    const ChanFile file = named_by_shot(names, [&] { return load_chan_file(path); });
    if (file.has_vfov && f.has("focal_mm"))
        f.at("focal_mm").fail("expected no \"focal_mm\": " + path + " gives the field of view on every line");
    if (!file.has_vfov && !f.has("focal_mm"))
        f.fail("missing required key \"focal_mm\" (" + path + " has no vfov_deg column)");
    const double focal = file.has_vfov ? 0.0 : f.at("focal_mm").positive_number();
    const double first = file.samples.front().frame + offset, last = file.samples.back().frame + offset;
    if (first > shot.frame_start || last < shot.frame_end)
        named_by_shot(names, [&] {
            throw InputError(path, "", "its lines run from frame " + number_text(first) + " to " + number_text(last) +
                                           " (frame_offset " + number_text(offset) + "), the shot's frames from " +
                                           std::to_string(shot.frame_start) + " to " +
                                           std::to_string(shot.frame_end) + ": expected a line for every frame of the shot");
        });
    std::vector<CameraKey> keys;
    for (const ChanSample& s : file.samples) {
        CameraKey k;
        k.frame = s.frame + offset;
        k.position = s.translate;
        k.rotation_deg = s.rotate_deg;
        if (!keys.empty())
            for (int a = 0; a < 3; ++a) k.rotation_deg[a] = unwrapped(k.rotation_deg[a], keys.back().rotation_deg[a]);
        k.focal_mm = file.has_vfov ? focal_for_fov(s.vfov_deg, back.height) : focal;
        keys.push_back(k);
    }
    return CameraPath(std::move(keys), CameraPath::Aim::Rotation, back.width, back.height, EulerOrder::ZXY);
}

}  // namespace

bool names_camera_file(const JsonField& camera) {
    return camera.value().is_object() && (camera.has("gltf") || camera.has("chan"));
}

CameraPath read_camera_file(const JsonField& f, const Shot& shot) {
    if (f.has("gltf") && f.has("chan")) f.at("chan").fail("expected either \"gltf\" or \"chan\", not both");
    if (f.has("keys"))
        f.at("keys").fail(std::string("expected no \"keys\" with \"") + (f.has("gltf") ? "gltf" : "chan") +
                          "\": the file's camera is the path");
    return f.has("gltf") ? read_gltf(f, shot) : read_chan(f, shot);
}

}  // namespace kao
