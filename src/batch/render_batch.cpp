// Render batch: the frame loop around FrameRenderer and the EXR writer.
#include "batch/render_batch.h"
#include "base/error.h"
#include "base/stopwatch.h"
#include "batch/atomic_output.h"
#include "batch/host_name.h"
#include "batch/process_memory.h"
#include "io/exr_frame_check.h"
#include "io/exr_writer.h"
#include "render/frame_prefetch.h"
#include "io/frame_pattern.h"
#include <filesystem>
#include <future>
#include <memory>

namespace kao {

namespace {

ExrMetadata metadata_of(const LoadedShot& loaded, const FrameResult& r, int frame) {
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
    // Where and how the frame was made, for the compositor and for a farm's logs: the shot's
    // absolute path (a farm node's working folder is not the artist's), the host, the colour
    // space the pixels are in, the lens and filmback, the samples and the render's seconds.
    meta.strings["kao/shotFile"] = std::filesystem::absolute(shot.path).lexically_normal().string();
    meta.strings["kao/shotHash"] = shot.hash;  // of the bytes load_shot read
    meta.strings["kao/frame"] = std::to_string(frame);
    meta.strings["kao/host"] = host_name();
    meta.strings["kao/colorSpace"] = loaded.color().working_space();
    const CameraState lens = shot.camera.at(frame);
    meta.numbers["kao/focalLengthMm"] = lens.focal_mm;
    meta.numbers["kao/filmbackWidthMm"] = lens.filmback_w_mm;
    meta.numbers["kao/filmbackHeightMm"] = lens.filmback_h_mm;
    meta.numbers["kao/samples"] = shot.settings.samples;
    const FrameTimings& t = r.seconds;
    meta.numbers["kao/renderSeconds"] = t.evaluate + t.tessellate + t.bvh + t.trace;
    return meta;
}

// A rendered frame on its way to disk: written on its own thread while the next frame renders
// (the write is mostly waiting for fsync), so the batch's wall time is the renders' alone.
struct FrameWrite {
    int frame = 0;
    std::string path;
    FrameSeconds seconds;  // check and render filled before the write starts; write by the write
    size_t position = 0;   // in the batch's frame list
    std::future<void> done;
};

// Starts writing `r` (the EXR and any preview) to `path` through a temporary file.
std::future<void> start_write(const LoadedShot& loaded, const BatchOptions& options, int frame, const std::string& path,
                              FrameResult r, double& write_seconds) {
    return std::async(std::launch::async, [&loaded, &options, frame, path, &write_seconds,
                                           r = std::move(r)] {
        const Stopwatch clock;
        const ExrMetadata meta = metadata_of(loaded, r, frame);
        remove_stale_temp_files(path);
        write_atomically(path, [&](const std::string& temp) { write_exr(temp, r.film, meta, options.compression); });
        if (!options.preview.format.empty())
            write_atomically(preview_path(path, options.preview), [&](const std::string& temp) {
                write_preview(temp, r.film, options.preview, loaded.color());
            });
        write_seconds = clock.seconds();
    });
}

}  // namespace

BatchTotals render_batch(const LoadedShot& loaded, const BatchOptions& options, BatchLog& log) {
    const Stopwatch batch_clock;
    const Shot& shot = loaded.shot();
    const ExpectedFrame expected = expected_frame(shot.format, shot.settings.aovs);
    const size_t total = options.frames.size();
    BatchTotals totals;
    double frame_seconds = 0;  // of the frames rendered (done or failed): the ETA's rate
    int rendered = 0;
    const auto report_progress = [&](size_t finished) {
        log.progress(finished, total, rendered ? frame_seconds / rendered * double(total - finished) : 0.0);
    };
    const auto frame_ended = [&](size_t position, double seconds) {
        frame_seconds += seconds;
        ++rendered;
        report_progress(position + 1);
    };
    // The frame being written, finished (its line logged) before the next one starts writing,
    // before a skipped frame's line, and at the end, so the log stays in frame order.
    std::unique_ptr<FrameWrite> writing;
    const auto finish_write = [&] {
        if (!writing) return;
        try {
            writing->done.get();
            writing->seconds.total = writing->seconds.check + writing->seconds.render + writing->seconds.write;
            ++totals.done;
            log.frame_done(writing->frame, writing->path, writing->seconds, rss_mb(), peak_rss_mb());
        } catch (const std::exception& e) {
            totals.failed.push_back(writing->frame);
            log.frame_failed(writing->frame, e.what());
        }
        frame_ended(writing->position, writing->seconds.check + writing->seconds.render + writing->seconds.write);
        writing.reset();
    };
    // The next frame to render is prepared while this one is traced (render/frame_prefetch); with
    // --resume, only when it is not already complete.
    FramePrefetch ahead(loaded.renderer(), options.stop);
    const auto next_to_render = [&](size_t i) -> std::optional<int> {
        if (i + 1 >= total) return std::nullopt;
        const int next = options.frames[i + 1];
        if (options.resume && check_exr_frame(expand_frame_pattern(options.output_pattern, next), expected).complete)
            return std::nullopt;
        return next;
    };
    for (size_t i = 0; i < total; ++i) {
        if (options.stop && options.stop->requested()) break;
        const int frame = options.frames[i];
        const std::string path = expand_frame_pattern(options.output_pattern, frame);
        FrameSeconds s;
        if (options.resume) {
            const Stopwatch check_clock;
            const FrameCheck check = check_exr_frame(path, expected);
            s.check = check_clock.seconds();
            if (check.complete) {
                finish_write();
                ++totals.skipped;
                log.frame_skipped(frame, path, s.check);
                report_progress(i + 1);
                continue;
            }
            if (check.problem != "missing") log.frame_redone(frame, path, check.problem);
        }
        const Stopwatch render_clock;
        FrameResult r;
        try {
            r = loaded.renderer().trace(ahead.take(frame, next_to_render(i)), options.stop);
        } catch (const Stopped&) {
            break;
        } catch (const std::exception& e) {
            finish_write();
            totals.failed.push_back(frame);
            log.frame_failed(frame, e.what());
            frame_ended(i, s.check + render_clock.seconds());
            continue;
        }
        // The integrator always traces the pixel-centre ray and fills depth; the shot decides
        // whether Z is delivered.
        if (!shot.settings.aovs.z) r.film.depth.clear();
        s.render = render_clock.seconds();
        finish_write();
        writing = std::make_unique<FrameWrite>();
        *writing = FrameWrite{frame, path, s, i, {}};
        writing->done = start_write(loaded, options, frame, path, std::move(r), writing->seconds.write);
    }
    finish_write();
    if (options.stop && options.stop->requested()) {
        totals.stopped_by = options.stop->signal();
        log.stopped(totals.stopped_by);
    }
    totals.wall_seconds = batch_clock.seconds();
    return totals;
}

}  // namespace kao
