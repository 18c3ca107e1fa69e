// Render batch: the frame loop around FrameRenderer and the EXR writer.
#include "batch/render_batch.h"
#include "base/error.h"
#include "batch/atomic_output.h"
#include "batch/peak_memory.h"
#include "io/exr_frame_check.h"
#include "io/exr_writer.h"
#include "io/file_hash.h"
#include "io/frame_pattern.h"
#include <chrono>

namespace kao {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

ExrMetadata metadata_of(const LoadedShot& loaded, const FrameResult& r, int frame, const std::string& shot_hash) {
    const Shot& shot = loaded.shot();
    ExrMetadata meta;
    meta.rate = shot.rate;
    meta.world_to_camera = r.world_to_camera;
    meta.world_to_ndc = r.world_to_ndc;
    meta.pixel_aspect = shot.format.pixel_aspect;
    meta.working_space = loaded.color().working_space();
    meta.timecode = timecode_of(shot, frame);
    meta.overscan_percent = shot.settings.overscan_percent;
    meta.software = std::string("kao ") + KAO_VERSION_STRING;
    meta.strings["kao/shotFile"] = shot.path;
    meta.strings["kao/shotHash"] = shot_hash;
    meta.strings["kao/frame"] = std::to_string(frame);
    return meta;
}

// Renders one frame and moves its files into place; the split of its time into `s`.
void render_frame(const LoadedShot& loaded, const BatchOptions& options, ExrCompression compression,
                  const std::string& shot_hash, int frame, const std::string& path, FrameSeconds& s) {
    auto t = Clock::now();
    FrameResult r = loaded.renderer().render(frame, options.stop);
    // The integrator always traces the pixel-centre ray and fills depth; the shot decides
    // whether Z is delivered.
    if (!loaded.shot().settings.aovs.z) r.film.depth.clear();
    s.render = since(t);
    t = Clock::now();
    const ExrMetadata meta = metadata_of(loaded, r, frame, shot_hash);
    remove_stale_temp_files(path);
    write_atomically(path, [&](const std::string& temp) { write_exr(temp, r.film, meta, compression); });
    if (!options.preview.format.empty())
        write_atomically(preview_path(path, options.preview), [&](const std::string& temp) {
            write_preview(temp, r.film, options.preview, loaded.color());
        });
    s.write = since(t);
}

}  // namespace

BatchTotals render_batch(const LoadedShot& loaded, const BatchOptions& options, BatchLog& log) {
    const auto start = Clock::now();
    const Shot& shot = loaded.shot();
    const ExrCompression compression = parse_exr_compression(options.compression, "--compression");
    const ExpectedFrame expected = expected_frame(shot.format, shot.settings.aovs);
    const std::string shot_hash = file_hash(shot.path);
    BatchTotals totals;
    double rendering_seconds = 0;  // of the frames rendered (done or failed): the ETA's rate
    int rendered = 0;
    const size_t total = options.frames.size();
    const auto report_progress = [&](size_t finished) {
        log.progress(finished, total, rendered ? rendering_seconds / rendered * double(total - finished) : 0.0);
    };
    for (size_t i = 0; i < total; ++i) {
        if (options.stop && options.stop->requested()) break;
        const int frame = options.frames[i];
        const auto t0 = Clock::now();
        const std::string path = expand_frame_pattern(options.output_pattern, frame);
        FrameSeconds s;
        if (options.resume) {
            const FrameCheck check = check_exr_frame(path, expected);
            s.check = since(t0);
            if (check.complete) {
                ++totals.skipped;
                log.frame_skipped(frame, path, s.check);
                report_progress(i + 1);
                continue;
            }
            if (check.problem != "missing") log.frame_redone(frame, path, check.problem);
        }
        try {
            render_frame(loaded, options, compression, shot_hash, frame, path, s);
            s.total = since(t0);
            ++totals.done;
            log.frame_done(frame, path, s, peak_rss_mb());
        } catch (const Stopped&) {
            break;
        } catch (const std::exception& e) {
            totals.failed.push_back(frame);
            log.frame_failed(frame, e.what());
        }
        rendering_seconds += since(t0);
        ++rendered;
        report_progress(i + 1);
    }
    if (options.stop && options.stop->requested()) {
        totals.stopped_by = options.stop->signal();
        log.stopped(totals.stopped_by);
    }
    totals.wall_seconds = since(start);
    return totals;
}

}  // namespace kao
