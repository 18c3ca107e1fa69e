// The kao command line with CLI11: `render` and `check` here; `build`, `expression encode|apply|sheet`,
// `export` and `edit` from their own files (cli/*_command); every error mapped to its exit code.
#include "cli/cli.h"
#include "cli/build_command.h"
#include "cli/edit_command.h"
#include "cli/expression_command.h"
#include "cli/expression_sheet_command.h"
#include "cli/export_command.h"
#include "cli/resolution_option.h"
#include "render/preview_fast.h"
#include "base/cpu_count.h"
#include "base/error.h"
#include "base/exit_codes.h"
#include "base/stopwatch.h"
#include "batch/atomic_output.h"
#include "batch/render_batch.h"
#include "batch/stop_signals.h"
#include "io/exr_writer.h"
#include "io/frame_pattern.h"
#include "io/frame_range.h"
#include "io/shot_file.h"
#include <CLI/CLI.hpp>
#include <tbb/global_control.h>
#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>

namespace kao {

namespace {

// Options shared by render and check: what to render, overrides of the shot's settings.
struct RenderRequest {
    std::string shot_path;
    std::string frames;
    std::string out;
    int samples = 0;
    std::string resolution;
    std::string compression;
    double dicing_rate = 0;
    int threads = 0;
    PreviewSettings preview;
    bool preview_fast = false;
    bool resume = false;
    std::string log_json;
};

void add_request_options(CLI::App& cmd, RenderRequest& r) {
    cmd.add_option("shot", r.shot_path, "Shot file (JSON)")->required();
    cmd.add_option("--frames", r.frames, "Frames to render: 1-100, 1-100x5, 1,5,9-12 (default: the shot's)");
    cmd.add_option("--out", r.out, "Output pattern, #### or %04d for the frame (default: the shot's)");
    cmd.add_option("--samples", r.samples, "Samples per pixel")->check(CLI::Range(1, kMaxSamples));
    cmd.add_option("--resolution", r.resolution, "Image size WxH, e.g. 1920x1080");
    cmd.add_option("--compression", r.compression, "EXR compression: none rle zips zip piz pxr24 b44 b44a dwaa dwab");
    cmd.add_option("--dicing-rate", r.dicing_rate, "Tessellation edge length in pixels (at least 0.25)")
        ->check(CLI::Range(kMinDicingRatePx, std::numeric_limits<double>::max()));
    cmd.add_option("--threads", r.threads, "Worker threads (default: SLURM_CPUS_PER_TASK, else all cores)")
        ->check(CLI::Range(1, 1024));
    cmd.add_option("--preview", r.preview.format, "Also write png or jpg previews beside the EXRs (dailies)");
    cmd.add_option("--display", r.preview.display, "The previews' OCIO display (default sRGB)");
    cmd.add_option("--view", r.preview.view, "The previews' OCIO view (default Standard)");
    cmd.add_flag("--preview-fast", r.preview_fast,
                 "Fast preview: 1 sample through each pixel centre, 1 per light, coarser dicing, no motion blur");
    cmd.add_flag("--resume", r.resume, "Skip frames whose EXR is already complete; render missing or broken ones");
    cmd.add_option("--log-json", r.log_json, "Also write the batch log as JSON lines to this file");
}

// A shot ready to render: loaded, with the command line applied and its binding made, and the
// batch's options.
struct Prepared {
    std::unique_ptr<LoadedShot> loaded;
    BatchOptions batch;
};

// The shot with the command line's overrides applied. The overrides are read first: a mistake
// on the command line is named before the shot's faces are made (a head fit each).
Shot overridden_shot(const RenderRequest& r, DecodedPhotos& photos) {
    if (r.preview_fast && r.samples > 1)
        throw InputError("--preview-fast", "", "renders 1 sample per pixel; --samples " + std::to_string(r.samples) +
                                                   " asks for more (leave --samples out)");
    if (!r.resolution.empty()) parse_resolution(r.resolution);
    std::optional<ExrCompression> compression;
    if (!r.compression.empty()) compression = parse_exr_compression(r.compression, "--compression");
    Shot shot = load_shot(r.shot_path, photos);
    if (r.preview_fast) make_preview_fast(shot.settings);
    if (r.samples > 0) shot.settings.samples = r.samples;
    if (r.dicing_rate > 0) shot.settings.dicing_rate_px = r.dicing_rate;
    if (!r.resolution.empty()) apply_resolution(r.resolution, shot.settings.overscan_percent, shot.format);
    if (compression) shot.settings.compression = *compression;
    return shot;
}

// A frame the shot does not have is a typo (a farm chunk past the end, 95-110 for 1-100), not a
// request to hold the last pose: refused before any frame renders.
void check_frames_in_shot(const std::vector<int>& frames, const Shot& shot) {
    std::vector<int> outside;
    for (int f : frames)
        if (f < shot.frame_start || f > shot.frame_end) outside.push_back(f);
    if (outside.empty()) return;
    const auto [lo, hi] = std::minmax_element(outside.begin(), outside.end());
    const std::string which = outside.size() == 1 ? "frame " + std::to_string(*lo)
                                                  : std::to_string(outside.size()) + " frames (" + std::to_string(*lo) +
                                                        " to " + std::to_string(*hi) + ")";
    throw InputError("--frames", "", which + " outside the shot's frames " + std::to_string(shot.frame_start) + "-" +
                                         std::to_string(shot.frame_end) + " (" + shot.path + ": /frames)");
}

// Loads the shot and applies the command line; every problem is an InputError, found before
// any frame renders.
Prepared prepare(const RenderRequest& r) {
    Prepared p;
    DecodedPhotos photos;  // the faces' photos, decoded once for the head fit and the skin
    Shot shot = overridden_shot(r, photos);
    if (r.frames.empty()) {
        for (int f = shot.frame_start; f <= shot.frame_end; ++f) p.batch.frames.push_back(f);
    } else {
        p.batch.frames = parse_frame_range(r.frames, "--frames");
        check_frames_in_shot(p.batch.frames, shot);
    }
    p.batch.output_pattern = r.out.empty() ? shot.output : r.out;
    if (p.batch.frames.size() > 1 && !has_frame_token(p.batch.output_pattern))
        throw InputError(r.out.empty() ? shot.path : "--out", r.out.empty() ? "/output" : "",
                         "expected a frame pattern (#### or %04d) to write " +
                             std::to_string(p.batch.frames.size()) + " frames, got \"" + p.batch.output_pattern + "\"");
    p.batch.compression = shot.settings.compression;
    check_preview(r.preview, *color_config_of(shot), "--preview");
    p.batch.preview = r.preview;
    p.batch.resume = r.resume;
    check_output_folder(expand_frame_pattern(p.batch.output_pattern, p.batch.frames.front()));
    p.loaded = std::make_unique<LoadedShot>(std::move(shot), photos);
    return p;
}

// --threads, else the farm's SLURM_CPUS_PER_TASK, else the CPUs of the process's CPU set (a
// container's or farm slot's, taskset's), which TBB's arena is also sized by.
int thread_count(const RenderRequest& r) {
    if (r.threads > 0) return r.threads;
    if (const char* slurm = std::getenv("SLURM_CPUS_PER_TASK")) {
        char* end = nullptr;
        const long n = std::strtol(slurm, &end, 10);
        if (end != slurm && *end == '\0' && n >= 1 && n <= 1024) return int(n);
        throw InputError("SLURM_CPUS_PER_TASK", "", "expected a whole number of threads, got \"" + std::string(slurm) + "\"");
    }
    return usable_cpu_count();
}

// Start-up is measured from the program's start (static initialisation, before main).
const Stopwatch g_process_clock;

int render_command(const RenderRequest& r) {
    StopRequest& stop = install_stop_signals();
    const int threads = thread_count(r);
    const tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, size_t(threads));
    set_exr_threads(threads);
    std::optional<BatchLog> log;  // opened once the shot is known good; outlives the warnings' listener
    WarningsToLog warnings;       // the shot's loading warns before the log opens
    Prepared p = prepare(r);
    log.emplace(std::cout, r.log_json);
    p.batch.stop = &stop;
    log->started(p.batch.frames.size(), threads, g_process_clock.seconds(), p.loaded->shot().path);
    warnings.attach(*log);
    const BatchTotals t = render_batch(*p.loaded, p.batch, *log);
    log->summary(t);
    if (t.stopped_by) return 128 + t.stopped_by;
    return t.failed.empty() ? 0 : 1;
}

int check_command(const RenderRequest& r) {
    const Prepared p = prepare(r);
    const Shot& shot = p.loaded->shot();
    thread_count(r);
    std::cout << shot.path << ": ok (" << p.batch.frames.size() << " frames, " << shot.surfaces.size() << " surfaces, "
              << shot.faces.size() << " faces, " << shot.format.width << "x" << shot.format.height
              << "; every file it names loaded, output folder writable)" << std::endl;
    return 0;
}

}  // namespace

int run_cli(int argc, char** argv) {
    CLI::App app{"kao: offline renderer for broadcast character animation of faces"};
    app.set_version_flag("--version", std::string("kao ") + KAO_VERSION_STRING);
    app.require_subcommand(1);
    RenderRequest render_req, check_req;
    CLI::App* render = app.add_subcommand("render", "Render frames of a shot to EXR");
    add_request_options(*render, render_req);
    CLI::App* check = app.add_subcommand("check", "Validate a shot and the command line; render nothing");
    add_request_options(*check, check_req);
    BuildRequest build_req;
    CLI::App* build = app.add_subcommand("build", "Build a neutral face from its face file (photos and feature points)");
    add_build_options(*build, build_req);
    ExpressionRequest expr_req;
    const ExpressionCommands expr = add_expression_commands(app, expr_req);
    ExportRequest export_req;
    CLI::App* exporter = add_export_command(app, export_req);
    EditRequest edit_req;
    CLI::App* edit = add_edit_command(app, edit_req);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : 2;
    }
    return run_with_exit_codes("kao", [&] {
        if (render->parsed()) return render_command(render_req);
        if (check->parsed()) return check_command(check_req);
        if (build->parsed()) return build_command(build_req);
        if (expr.encode->parsed()) return expression_encode_command(expr_req);
        if (expr.apply->parsed()) return expression_apply_command(expr_req);
        if (expr.sheet->parsed()) return expression_sheet_command(expr_req);
        if (exporter->parsed()) return export_command(export_req);
        if (edit->parsed()) return edit_command(edit_req);
        return 2;
    });
}

}  // namespace kao
