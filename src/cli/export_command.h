// `kao export SHOT.json|FACE.json -o OUT.glb [--frames RANGE] [--dicing-rate PX] [--resolution WxH]
// [--texture-size N] [--expressions DIR]` [issue 7]: a shot's faces (or one face file with an expression library)
// as a glTF binary with morph targets, baked texture, eyes, camera and lights (export/face_export.h).
#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace kao {

struct ExportRequest {
    std::string input_path, output_path, frames, expressions_dir, resolution;
    double dicing_rate = 4;
    int texture_px = 2048;
};

CLI::App* add_export_command(CLI::App& app, ExportRequest& r);
int export_command(const ExportRequest& r);

}  // namespace kao
