// `kao edit`: the face file opened (or created from two photos), the page served until SIGINT or
// SIGTERM. The signals are taken by a thread of their own (sigwait), which stops the server.
#include "cli/edit_command.h"
#include "base/error.h"
#include "edit/edit_server.h"
#include <csignal>
#include <filesystem>
#include <iostream>
#include <pthread.h>
#include <thread>

namespace kao {

CLI::App* add_edit_command(CLI::App& app, EditRequest& r) {
    CLI::App* cmd = app.add_subcommand("edit", "Set up a face's feature points on its photos in a browser page, with a live view");
    cmd->add_option("face", r.face_path, "Face file (face.json); created when it does not exist and --front and --side are given")
        ->required();
    cmd->add_option("--port", r.port, "Port on 127.0.0.1 (0: a free one, printed)")->check(CLI::Range(0, 65535));
    cmd->add_option("--front", r.front_image, "The front photo, to create a new face file");
    cmd->add_option("--side", r.side_image, "The side photo (showing the subject's right), to create a new face file");
    cmd->add_option("--expressions", r.expressions_dir, "Expression library for the view's slider (default: scenes/expressions beside the face's scenes folder, if any)");
    cmd->add_option("--view-size", r.view_size, "The rendered view's size in pixels")->check(CLI::Range(64, 2048));
    return cmd;
}

namespace {

// The library the view poses with: --expressions, else the repository's scenes/expressions when
// the face is under a scenes folder (the demo's), else none.
std::string expression_library(const EditRequest& r) {
    namespace fs = std::filesystem;
    if (!r.expressions_dir.empty()) return r.expressions_dir;
    for (fs::path p = fs::absolute(r.face_path).parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
        if (p.filename() == "scenes" && fs::is_directory(p / "expressions")) return (p / "expressions").string();
    return "";
}

void open_or_create(const EditRequest& r) {
    const bool exists = std::filesystem::exists(r.face_path);
    const bool photos = !r.front_image.empty() || !r.side_image.empty();
    if (exists && photos)
        throw InputError(r.face_path, "", "exists already: --front and --side only create a new face file (leave them out to edit it)");
    if (!exists && (r.front_image.empty() || r.side_image.empty()))
        throw InputError(r.face_path, "", "no such face file: give --front IMG and --side IMG to create it");
    if (!exists) EditSession::create_face_file(r.face_path, r.front_image, r.side_image);
}

}  // namespace

int edit_command(const EditRequest& r) {
    // SIGINT and SIGTERM are blocked first, before any thread starts (the session's view and
    // refit threads, TBB's workers, the server's: they inherit the mask), and taken by the
    // waiter below; one that comes while the face is read waits for it.
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGINT);
    sigaddset(&stop_signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
    open_or_create(r);
    EditOptions options;
    options.expressions_dir = expression_library(r);
    options.view_size = r.view_size;
    EditSession session(r.face_path, options);
    EditServer server(session);
    server.bind(r.port);
    // The address carries the session's token: the page opened from it is the only one served.
    std::cout << "kao edit: " << r.face_path << " at " << server.page_address() << " (Ctrl-C stops)" << std::endl;
    int caught = 0;
    std::thread waiter([&] {
        sigwait(&stop_signals, &caught);
        server.stop();
    });
    server.serve();
    if (!caught) pthread_kill(waiter.native_handle(), SIGTERM);  // the server ended by itself
    waiter.join();
    if (session.dirty()) std::cerr << "kao edit: " << r.face_path << ": unsaved changes were not written" << std::endl;
    std::cout << "kao edit: stopped" << std::endl;
    return 0;
}

}  // namespace kao
