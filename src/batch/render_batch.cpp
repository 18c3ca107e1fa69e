// Render batch: the frame loop around FrameRenderer and the EXR writer.
#include "batch/render_batch.h"
#include "base/error.h"
#include "batch/atomic_output.h"
#include "io/exr_writer.h"
#include "io/file_hash.h"
#include "io/frame_pattern.h"
#include "io/light_binding.h"
#include "io/shader_binding.h"
#include "render/frame_renderer.h"
#include <chrono>
#include <cstdio>
#include <ostream>

namespace kao {

namespace {
std::string seconds_text(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2fs", s);
    return buf;
}
}  // namespace

BatchSummary render_batch(const Shot& shot, const BatchOptions& options, std::ostream& log) {
    const auto start = std::chrono::steady_clock::now();
    const ExrCompression compression = parse_exr_compression(options.compression, "--compression");
    const BoundShaders shaders = bind_shaders(shot);
    const BoundLights lights = bind_lights(shot);
    const std::shared_ptr<const ColorConfig> color = color_config_of(shot);
    const FrameRenderer renderer(shot, shaders.per_surface(), lights.emitters());
    const std::string shot_hash = file_hash(shot.path);
    BatchSummary summary;
    for (int frame : options.frames) {
        const auto t0 = std::chrono::steady_clock::now();
        const std::string path = expand_frame_pattern(options.output_pattern, frame);
        try {
            FrameResult r = renderer.render(frame);
            // The integrator always traces the pixel-centre ray and fills depth; the shot decides
            // whether Z is delivered.
            if (!shot.settings.aovs.z) r.film.depth.clear();
            ExrMetadata meta;
            meta.rate = shot.rate;
            meta.world_to_camera = r.world_to_camera;
            meta.world_to_ndc = r.world_to_ndc;
            meta.pixel_aspect = shot.format.pixel_aspect;
            meta.working_space = color->working_space();
            meta.timecode = timecode_of(shot, frame);
            meta.overscan_percent = shot.settings.overscan_percent;
            meta.software = std::string("kao ") + KAO_VERSION_STRING;
            meta.strings["kao/shotFile"] = shot.path;
            meta.strings["kao/shotHash"] = shot_hash;
            meta.strings["kao/frame"] = std::to_string(frame);
            make_parent_folder(path);
            write_atomically(path, [&](const std::string& temp) { write_exr(temp, r.film, meta, compression); });
            if (!options.preview.format.empty())
                write_atomically(preview_path(path, options.preview), [&](const std::string& temp) {
                    write_preview(temp, r.film, options.preview, *color);
                });
            ++summary.done;
            const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            log << "FRAME " << frame << " DONE " << seconds_text(s) << " " << path << std::endl;
        } catch (const std::exception& e) {
            summary.failed.push_back(frame);
            log << "FRAME " << frame << " FAILED " << e.what() << std::endl;
        }
    }
    summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return summary;
}

}  // namespace kao
