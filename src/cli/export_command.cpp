// kao export: the input read as a shot, or a face file placed in a one-face shot of its own (made
// in memory).
#include "cli/export_command.h"
#include "cli/resolution_option.h"
#include "base/error.h"
#include "base/file_read.h"
#include "base/warnings.h"
#include "batch/atomic_output.h"
#include "export/face_export.h"
#include "io/expression_file.h"
#include "io/frame_range.h"
#include "io/shot_file.h"
#include <nlohmann/json.hpp>
#include <filesystem>
#include <iostream>
#include <limits>

namespace kao {

namespace fs = std::filesystem;

CLI::App* add_export_command(CLI::App& app, ExportRequest& r) {
    CLI::App* cmd = app.add_subcommand("export", "Export a shot's faces (or a face file) as glTF binary (.glb)");
    cmd->add_option("input", r.input_path, "Shot file, or face file (kao_face)")->required();
    cmd->add_option("-o,--out", r.output_path, "The .glb to write")->required();
    cmd->add_option("--frames", r.frames, "Frames of the animation: 1-100 (default: the shot's)");
    cmd->add_option("--dicing-rate", r.dicing_rate, "Triangle edge length in pixels of the shot's film (default 4, at least 0.25)")
        ->check(CLI::Range(kMinDicingRatePx, std::numeric_limits<double>::max()));
    cmd->add_option("--resolution", r.resolution, "The film the dicing rate is measured on, WxH (default: the shot's)");
    cmd->add_option("--texture-size", r.texture_px, "The baked texture's width and height (default 2048)")
        ->check(CLI::Range(64, kMaxTextureSide));
    cmd->add_option("--expressions", r.expressions_dir,
                    "With a face file: the expression library to export as morph targets");
    return cmd;
}

namespace {

bool is_face_file(const std::string& path) {
    const nlohmann::json j = nlohmann::json::parse(read_text_file(path, "file"), nullptr, false);
    return j.is_object() && j.contains("kao_face");
}

// A face file seen from the front (the demo face's frontal camera, one key light) in a one-face
// shot of its own, made in memory as load_shot makes a shot file's face; posed by nothing, with
// the library's expressions (if given) as its morph targets.
Shot face_shot(const ExportRequest& r, DecodedPhotos& photos) {
    Shot shot;
    shot.path = r.input_path;
    shot.format = Format{1920, 1080, 1.0};
    FaceInstance face = load_face_instance(fs::absolute(r.input_path).string(),
                                           fs::path(r.input_path).parent_path().filename().string(), photos);
    if (!r.expressions_dir.empty()) {
        auto library = std::make_shared<FaceAnimation>();
        std::vector<std::string> warnings;
        library->expressions = load_expression_folder(r.expressions_dir, &warnings);
        for (const std::string& w : warnings) warn({r.expressions_dir, "", w});
        face.animation = std::move(library);
    }
    shot.faces = {std::move(face)};
    CameraKey key;
    key.frame = 1;
    key.position = Vec3d(0, 1.5, 18);
    key.look_at = Vec3d(0, 0.4, 0);
    key.focal_mm = 45;
    shot.camera = CameraPath({key}, CameraPath::Aim::LookAt, 36, 24);
    DistantLight light;
    light.direction = Vec3d(0.45, 0.55, 1.0).normalized();
    light.intensity = 1.6;
    shot.lights.distant = {light};
    return shot;
}

}  // namespace

int export_command(const ExportRequest& r) {
    check_output_folder(r.output_path);
    DecodedPhotos photos;  // the head fit's silhouettes and the bake's photos, decoded once
    Shot shot = is_face_file(r.input_path) ? face_shot(r, photos) : load_shot(r.input_path, photos);
    if (shot.faces.empty()) throw InputError(r.input_path, "/faces", "no face to export");
    if (!r.resolution.empty()) apply_resolution(r.resolution, shot.settings.overscan_percent, shot.format);
    FaceExportOptions options;
    if (!r.frames.empty()) options.frames = parse_frame_range(r.frames, "--frames");
    options.dicing_rate_px = r.dicing_rate;
    options.texture_px = r.texture_px;
    FaceExportSummary s;
    write_atomically(r.output_path, [&](const std::string& temp) { s = write_face_gltf(shot, options, temp, photos); });
    std::cout << r.output_path << ": " << s.triangles << " triangles, " << s.vertices << " vertices, "
              << s.morph_targets << " morph targets, " << s.frames << " frames" << std::endl;
    return 0;
}

}  // namespace kao
