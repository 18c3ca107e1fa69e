// `kao build FACE.json`: builds the neutral face [S3, S4] and reports on it (summary on stdout,
// --report JSON with the fields other tools read, --patches-out the patch network).
#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace kao {

struct BuildRequest {
    std::string face_path;
    std::string report_path;
    std::string patches_out;
    std::string reference_mesh;
    std::string inspect_dir;
    bool snap_outline = false;
    bool analytic_shape = false;  // S3.1's analytic profiles instead of the head model
};

void add_build_options(CLI::App& cmd, BuildRequest& r);
int build_command(const BuildRequest& r);

}  // namespace kao
