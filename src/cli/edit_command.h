// `kao edit FACE.json [--port N] [--front IMG --side IMG] [--expressions DIR] [--view-size PX]`
// [S4.7, issue 17]: a face's feature points set up in a browser page served on 127.0.0.1
// (edit/edit_server), with a live view of the built face.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace kao {

struct EditRequest {
    std::string face_path, front_image, side_image, expressions_dir;
    int port = 8017;
    int view_size = 320;
};

CLI::App* add_edit_command(CLI::App& app, EditRequest& r);
int edit_command(const EditRequest& r);

}  // namespace kao
