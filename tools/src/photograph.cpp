// kao_photograph (run as tools/photograph): "photographs" a textured head scan the way the face
// model is entered [S4.1-S4.3]: a front and a side picture by parallel projection, textured and
// unlit, and face.json with the landmarks' pixel positions on each, as a user would click them.
//
// The mesh's frame: +Y up, the face looks toward +Z, the subject's left is +X. The front camera is
// on +Z looking along -Z (image right = +X). --side right (the default) photographs the subject's
// right side from -X looking along +X (image right = +Z: the nose points right); --side left from
// +X looking along -X (image right = -Z). Both photos share one scale s (units per pixel) and the
// vertical mapping y_px = cy - Y / s, so S4.3's y' = a y + b has a = 1, b = 0 exactly.
#include "base/error.h"
#include "base/exit_codes.h"
#include "photographer.h"
#include <CLI/CLI.hpp>
#include <filesystem>

namespace {

const char* const kConventions =
    "Mesh frame: +Y up, the face looks toward +Z, the subject's left is +X.\n"
    "front.png: camera on +Z looking along -Z; image right = +X (the subject's left).\n"
    "side.png, --side right (default): camera on -X looking along +X; image right = +Z (nose to the right).\n"
    "side.png, --side left: camera on +X looking along -X; image right = -Z (nose to the left).\n"
    "Parallel projection, one scale s for both photos; pixel (0, 0) is the top-left corner, pixel centres\n"
    "at +0.5. face.json's calibration: front X = (x_px - cx) s, Y = (cy - y_px) s; side Z = (z_px - cz) s\n"
    "(shows right) or -(z_px - cz) s (shows left), Y = (cy - y_px) s.\n"
    "Texture: TEXCOORD_0 with v bottom-up (image row = (1 - v) height), bilinear, unlit.\n"
    "Exit codes: 0 done, 2 bad input, 1 other failures.";

struct Options {
    std::string head, texture, landmarks, out;
    photographer::Settings settings;
};

void photograph(const Options& o) {
    const std::vector<photographer::Placed> given = photographer::load_landmarks(o.landmarks);
    const kao::TexturedMesh mesh = kao::load_gltf_mesh(o.head);
    if (mesh.texcoords.empty())
        throw kao::InputError(o.head, "", "no TEXCOORD_0: the mesh needs texture coordinates for --texture");
    const photographer::Texture texture = photographer::load_texture(o.texture);
    photographer::photograph(mesh, o.head, std::filesystem::path(o.head).stem().string(), texture, given, o.out,
                             o.settings);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"photograph: a front and a side photo of a textured head scan (parallel projection), "
                 "with face.json listing the landmarks' pixel positions"};
    app.footer(kConventions);
    Options o;
    app.add_option("head", o.head, "The head mesh, glTF 2.0 (.glb or .gltf) with TEXCOORD_0")->required();
    app.add_option("--texture", o.texture, "The colour texture (any image OpenImageIO reads), sRGB")->required();
    app.add_option("--landmarks", o.landmarks, "JSON {\"prn\": [x, y, z], ...}: landmarks in the mesh's frame")->required();
    app.add_option("--out", o.out, "Folder for front.png, side.png and face.json")->required();
    app.add_option("--size", o.settings.size, "Photo height in pixels (default 1024)")->check(CLI::Range(16, 16384));
    app.add_flag("--keep-hidden", o.settings.keep_hidden,
                 "Write landmarks hidden from a camera at their projection (where a user clicking an outline or "
                 "estimating a hidden point would put them), with a warning, instead of skipping them");
    app.add_option("--side", o.settings.side, "Which side of the subject the side photo shows: right (default) or left")
        ->check(CLI::IsMember({"right", "left"}));
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : 2;
    }
    return kao::run_with_exit_codes("photograph", [&] {
        photograph(o);
        return 0;
    });
}
