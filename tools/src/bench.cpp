// kao_bench: renders one frame of a shot at 1920x1080 and prints one JSON line with the seconds
// per stage (load, tessellate, BVH build, trace+shade, write), triangles, rays, rays per second
// (all, and per kind: camera, pixel-centre, shadow, environment) and peak RSS, and the Embree-alone
// ceiling measured after it on the very scene it traced (ray_ceiling.h).
// --sample-counts renders the frame at several counts (a line each; tools/bench --vs-cycles);
// --image-error IMAGE --against REF gives one frame's error against another (image_error.h).
// Its other modes: --face (kao build's stages, rebuilds), --animated (an animated shot's frames),
// --preview (a run of fast-preview frames: preview_fps, preview_rmse_vs_16spp), --expression-truth
// (the expression library against the head model's truth: expression_truth.h), --edit (kao edit's
// move to view over its own server: edit_latency.h).
#include "batch/atomic_output.h"
#include "cycles_scene.h"
#include "edit_latency.h"
#include "expression_truth.h"
#include "likeness.h"
#include "ray_ceiling.h"
#include "image_error.h"
#include "base/exit_codes.h"
#include "base/stopwatch.h"
#include "face/face_surface.h"
#include "face/neutral_input.h"
#include "expression/expression.h"
#include "io/expression_file.h"
#include "io/head_model_file.h"
#include "io/exr_writer.h"
#include "io/face_file.h"
#include "io/face_from_file.h"
#include "batch/shot_binding.h"
#include "io/shot_file.h"
#include "render/film_difference.h"
#include "render/frame_renderer.h"
#include "render/preview_fast.h"
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <tbb/task_arena.h>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>

namespace {

// --face: kao build's stages, repeated rebuilds after moving one point, and as many rebuilds with
// every expression of the ARKit library at weight 0.3, timed as an animated frame's (the blend,
// posed_input and build_face_surface: scene/shot.cpp) [S5.3].
int bench_face(const std::string& face_path, int rebuilds) {

    // The face made as every command makes it (io/face_from_file), then the S3 build as every
    // animated frame will run it.
    kao::Stopwatch stage;
    kao::shared_head_model();  // loaded once per process: timed apart from the fit
    const double model_seconds = stage.lap();
    kao::DecodedPhotos photos;
    kao::FaceMakingRecord record;
    const std::shared_ptr<const kao::MadeFace> made = kao::face_from_file(face_path, photos, {}, &record);
    const double making = stage.lap();
    const kao::FaceDescription& face = made->description;
    const kao::PhotoReconstruction& rec = made->reconstruction;
    const kao::FaceBuildInput& first = made->input;
    const kao::FaceSurface& neutral = *made->neutral;
    kao::FaceSurface s = neutral;
    std::vector<kao::Expression> arkit;  // the ARKit library, each file loaded once
    for (auto& [name, e] : kao::load_expression_folder("scenes/expressions/arkit")) arkit.push_back(std::move(e));
    // Interleaved, so that both kinds of rebuild see the same load on a shared machine and their
    // ratio holds when the absolute times do not.
    std::vector<double> times, all_weights, all_weights_decode;
    for (int k = 0; k < rebuilds; ++k) {
        // The head is fitted once per face: a moved point does not refit it.
        kao::FaceBuildInput in = kao::neutral_input(face, rec, first.head);
        in.points[size_t(k) % in.points.size()].position.y += 1e-3 * neutral.face_width;  // a moved point
        kao::Stopwatch rebuild;
        s = kao::build_face_surface(in);
        times.push_back(rebuild.lap());
        std::vector<kao::WeightedExpression> blend;
        for (const kao::Expression& e : arkit) blend.push_back({&e, 0.3});
        const kao::FaceBuildInput posed = kao::posed_input(kao::neutral_input(face, rec, first.head), neutral, blend);
        all_weights_decode.push_back(rebuild.seconds());
        s = kao::build_face_surface(posed);
        all_weights.push_back(rebuild.seconds());
    }
    std::sort(times.begin(), times.end());
    std::sort(all_weights.begin(), all_weights.end());
    std::sort(all_weights_decode.begin(), all_weights_decode.end());
    const double neutral_median = times[times.size() / 2], all_median = all_weights[all_weights.size() / 2];
    nlohmann::json j = {{"face", face_path},
                // The face file, its photos' silhouettes and S4.3: the making less the fit and build.
                {"load_and_reconstruct_seconds", making - record.head_fit_seconds - record.surface_seconds},
                {"head_model_load_seconds", model_seconds},
                {"head_fit_seconds", record.head_fit_seconds},
                {"first_build_seconds", record.surface_seconds},
                {"fit_and_build_seconds", record.head_fit_seconds + record.surface_seconds},
                {"rebuild_seconds_median", neutral_median},
                {"rebuild_seconds_max", times.back()},
                {"rebuild_all_weights_expressions", arkit.size()},
                {"rebuild_all_weights_seconds_median", all_median},
                {"rebuild_all_weights_seconds_max", all_weights.back()},
                {"rebuild_all_weights_over_neutral_rebuild", all_median / neutral_median},
                // Of which the blend and posed_input (the expressions' decode), the rest the S3 build.
                {"rebuild_all_weights_decode_seconds_median", all_weights_decode[all_weights_decode.size() / 2]},
                {"patches", neutral.patches().patches.size()}};
    std::cout << j.dump() << std::endl;
        return 0;
}

// The pixels of the display window (the delivered format, overscan left out) that the frame
// covers: alpha > 0 in the frame's own filtered alpha, so an edge pixel that any sample hit counts.
size_t covered_pixels(const kao::Film& film) {
    size_t covered = 0;
    for (int y = -film.y0; y < -film.y0 + film.display_height; ++y)
        for (int x = -film.x0; x < -film.x0 + film.display_width; ++x)
            covered += film.rgba[4 * film.index(x, y) + 3] > 0.0f;
    return covered;
}

// The median and the largest of a list of times.
nlohmann::json spread(std::vector<double> t) {
    std::sort(t.begin(), t.end());
    return {{"median", t[t.size() / 2]}, {"max", t.back()}};
}

// --animated: every frame of a shot's animated faces, per stage: the expression decode (weights,
// posed points), the S3 rebuild, and the patch assembly (what tessellation receives) [S5.3].
int bench_animated(const std::string& shot_path) {
    const kao::Shot shot = kao::load_shot(shot_path);
    std::vector<double> decode, rebuild, assemble, total;
    int slowest = 0;
    double slowest_seconds = 0;
    for (const kao::FaceInstance& face : shot.faces) {
        if (!face.animation) continue;
        const kao::FaceAnimation& a = *face.animation;
        for (int frame = shot.frame_start; frame <= shot.frame_end; ++frame) {
            const kao::Stopwatch whole;
            kao::Stopwatch stage;
            const kao::FaceBuildInput in = kao::posed_input(face.face->input, *face.face->neutral, a.blend_at(frame));
            decode.push_back(stage.lap());
            const kao::FaceSurface posed = kao::build_face_surface(in);
            rebuild.push_back(stage.lap());
            const kao::FacePatches patches = posed.patches(false);  // the reference is the neutral's
            assemble.push_back(stage.lap());
            total.push_back(whole.seconds());
            if (total.back() > slowest_seconds) slowest_seconds = total.back(), slowest = frame;
        }
    }
    if (total.empty()) {
        std::cerr << "kao_bench: " << shot_path << " has no animated face" << std::endl;
        return 2;
    }
    const nlohmann::json j = {{"shot", shot_path}, {"frames", total.size()}, {"decode_seconds", spread(decode)},
                              {"rebuild_seconds", spread(rebuild)}, {"assemble_seconds", spread(assemble)},
                              {"frame_seconds", spread(total)}, {"slowest_frame", slowest},
                              // Without the first frame (allocations and page faults of a cold start).
                              {"frame_seconds_after_first", spread(std::vector<double>(total.begin() + 1, total.end()))},
                              {"target_seconds", 0.020}};
    std::cout << j.dump() << std::endl;
    return 0;
}

// --preview: `frames` frames of the shot from `first` (default: the middle frame less half of them)
// at width x height in the fast preview, after one warm-up frame (the one before the run); frames
// per wall second as FrameRenderer::render_run renders them (each prepared while the one before
// is traced) and, measured first in the same run, one frame after another; the median seconds per
// stage (overlapping in the run); then the run's first frame rendered normally
// at 16 samples and the preview's relative RMSE against it (render/film_difference.h); with --out
// PATH both frames are written to look at (PATH.preview.exr, PATH.16spp.exr).
int bench_preview(const std::string& shot_path, int first, int frames, int width, int height, const std::string& out) {
    kao::DecodedPhotos photos;
    kao::Shot shot = kao::load_shot(shot_path, photos);
    shot.format.width = width;
    shot.format.height = height;
    const kao::Shot full_shot = [&] {
        kao::Shot s = shot;
        s.settings.samples = 16;
        return s;
    }();
    kao::make_preview_fast(shot.settings);
    if (first == 0) first = std::max(shot.frame_start + 1, (shot.frame_start + shot.frame_end) / 2 - frames / 2);
    const kao::ShotBinding bound = kao::bind_shot(shot, photos);
    const std::unique_ptr<kao::FrameRenderer> renderer = bound.renderer();
    renderer->render(first - 1);  // warm-up: caches, TBB's threads, first allocations
    std::vector<int> run;
    for (int f = first; f < first + frames; ++f) run.push_back(f);
    // The baseline in the same run: frame after frame, each prepared only once the one before it
    // is traced.
    const kao::Stopwatch alone;
    for (int f : run) renderer->render(f);
    const double wall_alone = alone.seconds();
    // The preview as kao renders a run: each frame prepared while the one before it is traced.
    std::vector<double> evaluate, tessellate, bvh, trace, frame_seconds;
    std::optional<kao::Film> preview;
    size_t triangles = 0;
    const kao::Stopwatch whole;
    kao::Stopwatch frame_clock;
    renderer->render_run(run, [&](int, kao::FrameResult&& r) {
        frame_seconds.push_back(frame_clock.lap());
        evaluate.push_back(r.seconds.evaluate);
        tessellate.push_back(r.seconds.tessellate);
        bvh.push_back(r.seconds.bvh);
        trace.push_back(r.seconds.trace);
        if (!preview) preview = std::move(r.film), triangles = r.triangles;
    });
    const double wall = whole.seconds();
    const kao::ShotBinding full_bound = kao::bind_shot(full_shot, photos);
    const kao::FrameResult full = full_bound.renderer()->render(first);
    if (!out.empty()) {  // the two frames compared, to look at
        kao::ExrMetadata meta;
        meta.rate = shot.rate;
        kao::write_exr(out + ".preview.exr", *preview, meta, kao::ExrCompression::Zip);
        kao::write_exr(out + ".16spp.exr", full.film, meta, kao::ExrCompression::Zip);
    }
    const nlohmann::json j = {
        {"shot", shot_path}, {"width", width}, {"height", height}, {"first_frame", first}, {"frames", frames},
        {"threads", tbb::this_task_arena::max_concurrency()}, {"samples", shot.settings.samples},
        {"dicing_rate_px", shot.settings.dicing_rate_px}, {"triangles", triangles},
        {"preview_fps", frames / wall}, {"wall_seconds", wall}, {"frame_seconds", spread(frame_seconds)},
        {"preview_fps_frame_by_frame", frames / wall_alone},
        {"stage_seconds_median", {{"evaluate", spread(evaluate)["median"]}, {"tessellate", spread(tessellate)["median"]},
                                  {"bvh_build", spread(bvh)["median"]}, {"trace_shade", spread(trace)["median"]}}},
        {"reference", {{"samples", 16}, {"triangles", full.triangles}, {"seconds", full.seconds.evaluate +
                       full.seconds.tessellate + full.seconds.bvh + full.seconds.trace}}},
        {"preview_rmse_vs_16spp", kao::relative_rmse(*preview, full.film)}};
    std::cout << j.dump() << std::endl;
    return 0;
}

// One kind of ray: how many, the thread-seconds spent tracing them, and rays per second over
// every thread (the rate the ceiling is measured at).
nlohmann::json ray_kind(const kao::RayKindStats& k, int threads) {
    return {{"rays", k.rays}, {"seconds", k.seconds},
            {"rays_per_second", k.seconds > 0 ? double(k.rays) * threads / k.seconds : 0.0}};
}

nlohmann::json ceiling_json(const kao::RayCeiling& c, size_t triangles, size_t primitives) {
    return {{"triangles", triangles}, {"embree_primitives", primitives}, {"threads", c.threads}, {"passes", c.passes},
            {"coherent_rays", c.coherent_rays}, {"incoherent_rays", c.incoherent_rays},
            {"coherent_rays_per_second", c.coherent_rays_per_second},
            {"coherent_single_rays_per_second", c.coherent_single_rays_per_second},
            {"incoherent_rays_per_second", c.incoherent_rays_per_second},
            {"incoherent_packet_rays_per_second", c.incoherent_packet_rays_per_second},
            {"coherent_hit_fraction", c.coherent_hit_fraction},
            {"incoherent_blocked_fraction", c.incoherent_blocked_fraction}};
}

// How the one-frame bench measures: camera rays in packets or singly, and the Embree-alone ceiling
// after the frame (skipped with --no-ceiling).
struct FrameBenchRays {
    std::string camera_rays = "packets";
    bool ceiling = true;
};

// The frame's rays by kind and, when the scene was kept, the ceiling and kao's rays over it.
void add_ray_figures(nlohmann::json& j, const kao::FrameResult& r, const std::string& camera_rays) {
    const int threads = tbb::this_task_arena::max_concurrency();
    // A camera ray's whole cost: made (sampler, filter, camera) and traced (packets in and out).
    kao::RayKindStats camera_made_and_traced = r.stats.camera;
    camera_made_and_traced.seconds += r.stats.camera_making.seconds;
    const nlohmann::json camera = ray_kind(camera_made_and_traced, threads);
    j["threads"] = threads;
    j["camera_rays"] = camera_rays;
    j["rays_by_kind"] = {{"camera", camera},
                         {"camera_tracing", ray_kind(r.stats.camera, threads)},
                         {"camera_making", ray_kind(r.stats.camera_making, threads)},
                         {"pixel_centre", ray_kind(r.stats.pixel_centre, threads)},
                         {"shadow", ray_kind(r.stats.shadow, threads)},
                         {"environment", ray_kind(r.stats.environment, threads)},
                         {"culled", ray_kind(r.stats.culled, threads)}};
    if (!r.scene) return;
    // After the frame and its peak RSS: the ceiling's rays are its own.
    const kao::RayCeiling c = kao::measure_ray_ceiling(*r.scene, *r.camera, r.film, r.frame_time);
    j["ceiling"] = ceiling_json(c, r.triangles, r.scene->primitive_count());
    const double coherent = c.coherent_rays_per_second, incoherent = c.incoherent_rays_per_second;
    j["camera_rays_per_second_over_ceiling"] = camera["rays_per_second"].get<double>() / coherent;
    j["camera_tracing_rays_per_second_over_ceiling"] =
        j["rays_by_kind"]["camera_tracing"]["rays_per_second"].get<double>() / coherent;
    j["shadow_rays_per_second_over_incoherent_ceiling"] =
        j["rays_by_kind"]["shadow"]["rays_per_second"].get<double>() / incoherent;
    j["environment_rays_per_second_over_incoherent_ceiling"] =
        j["rays_by_kind"]["environment"]["rays_per_second"].get<double>() / incoherent;
    // The whole trace and shade stage's rays against the coherent ceiling (the first figure).
    j["rays_per_second_over_ceiling"] = double(r.stats.rays) / r.seconds.trace / coherent;
}
// One frame of `shot` rendered at its samples and written to `out`: the JSON line of tools/bench.
nlohmann::json bench_frame(const kao::Shot& shot, kao::DecodedPhotos& photos, const std::string& shot_path, int frame,
                           const std::string& out, double load, const FrameBenchRays& rays) {
    const kao::ShotBinding bound = kao::bind_shot(shot, photos);  // kao render's start-up
    const std::unique_ptr<kao::FrameRenderer> renderer = bound.renderer();
    kao::FrameMeasuring measuring;
    measuring.time_rays = true;
    measuring.keep_scene = rays.ceiling;
    measuring.camera_packing = rays.camera_rays == "single" ? kao::RayPacking::Single : kao::RayPacking::Packets8;
    renderer->set_measuring(measuring);
    const kao::FrameResult r = renderer->render(frame);
    const kao::Stopwatch write_clock;
    kao::ExrMetadata meta;
    meta.rate = shot.rate;
    meta.world_to_camera = r.world_to_camera;
    meta.world_to_ndc = r.world_to_ndc;
    kao::write_exr(out, r.film, meta, kao::ExrCompression::Zip);
    const double write = write_clock.seconds();

    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    const size_t covered = covered_pixels(r.film);
    const double total = load + r.seconds.evaluate + r.seconds.tessellate + r.seconds.bvh + r.seconds.trace + write;
    nlohmann::json j = {{"shot", shot_path}, {"frame", frame}, {"width", shot.format.width}, {"height", shot.format.height},
            {"samples", shot.settings.samples}, {"seed", shot.settings.sample_seed}, {"out", out},
            {"seconds", {{"load", load}, {"evaluate", r.seconds.evaluate}, {"tessellate", r.seconds.tessellate},
                         {"dicing_plan", r.seconds.dicing_plan},
                         {"bvh_build", r.seconds.bvh}, {"trace_shade", r.seconds.trace}, {"write", write},
                         {"total", total}}},
            {"triangles", r.triangles}, {"covered_pixels", covered},
            {"triangles_per_covered_pixel", covered ? double(r.triangles) / double(covered) : 0.0},
            {"rays", r.stats.rays},
            {"rays_per_second", double(r.stats.rays) / r.seconds.trace},
            {"tessellate_bvh_fraction", (r.seconds.tessellate + r.seconds.bvh) / total},
            {"peak_rss_mib", double(ru.ru_maxrss) / 1024.0}};
    add_ray_figures(j, r, rays.camera_rays);
    return j;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"kao_bench: one frame, timed per stage"};
    std::string shot_path = "scenes/demo/shot.json", out = "/tmp/kao_bench.exr";
    int frame = 0, samples = 16, width = 1920, height = 1080;
    app.add_option("shot", shot_path, "Shot file");
    app.add_option("--frame", frame, "Frame (default: the shot's middle frame)");
    app.add_option("--samples", samples, "Samples per pixel");
    app.add_option("--width", width);
    app.add_option("--height", height);
    app.add_option("--out", out, "Where the frame is written");
    std::string face_path;
    int rebuilds = 50;
    app.add_option("--face", face_path, "Instead: time kao build's stages on this face file and repeated rebuilds");
    app.add_option("--rebuilds", rebuilds, "Rebuilds to time with --face");
    bool animated = false;
    app.add_flag("--animated", animated, "Instead: time every frame's decode + rebuild of the shot's animated faces");
    bool truth = false;
    kao::ExpressionTruthOptions t;
    kao::LikenessOptions likeness;
    std::vector<std::string> likeness_files;
    app.add_option("--likeness", likeness_files,
                   "Instead: FACE.json HEAD.glb: the built face's normals against its true head's through ten cameras")
        ->expected(2);
    app.add_option("--surface", likeness.surface, "--likeness: build (default), net or fitted-head: what stands for the face");
    app.add_option("--size", likeness.size, "--likeness: each view's size in pixels")->check(CLI::Range(64, 4096));
    app.add_flag("--expression-truth", truth,
                 "Instead: the ARKit library against the head model's own motion on seeded identities (JSON on stdout)");
    app.add_option("--seed", t.seed, "--expression-truth: the identities' seed (std::mt19937_64)");
    app.add_option("--heads", t.heads, "--expression-truth: how many identities")->check(CLI::Range(1, 1000));
    app.add_option("--expressions", t.only, "--expression-truth: only these of the library (names)")->delimiter(',');
    app.add_option("--library", t.library, "--expression-truth: the expression library folder (default scenes/expressions/arkit)");
    app.add_option("--keep", t.keep, "--expression-truth: keep the identities' photographs in this folder");
    bool edit = false;
    kao::EditLatencyOptions edit_options;
    app.add_flag("--edit", edit, "Instead: kao edit's move to view through its server (edit_move_to_view_seconds_p95)");
    app.add_option("--edit-face", edit_options.face, "--edit: the face file (default the demo face; never written)");
    app.add_option("--moves", edit_options.moves, "--edit: timed moves per series")->check(CLI::Range(1, 100000));
    std::string camera_rays = "packets";
    app.add_option("--camera-rays", camera_rays, "How kao traces camera rays: packets (8) or single (the same image)")
        ->check(CLI::IsMember({"packets", "single"}));
    bool preview = false;
    int preview_frames = 24;
    app.add_flag("--preview", preview, "Instead: a run of frames in the fast preview (preview_fps, preview_rmse_vs_16spp)");
    app.add_option("--preview-frames", preview_frames, "--preview: frames in the run")->check(CLI::Range(1, 10000));
    bool preview_fast = false;
    app.add_flag("--preview-fast", preview_fast, "Render the one frame in the fast preview (render/preview_fast.h)");
    bool no_ceiling = false;
    app.add_flag("--no-ceiling", no_ceiling, "Skip the Embree-alone ceiling after the frame");
    std::string cycles_dir;
    app.add_option("--export-cycles", cycles_dir, "Also write the frame's mesh and scene for tools/cycles_frame.py here");
    std::vector<int> sample_counts;
    std::string out_dir;
    app.add_option("--sample-counts", sample_counts, "Render the frame at each of these samples per pixel (a JSON line each)")
        ->delimiter(',')
        ->check(CLI::Range(1, 1 << 16));
    app.add_option("--out-dir", out_dir, "Write each count's frame as DIR/kao_<N>spp.exr (instead of --out)");
    uint32_t seed = 0;
    app.add_option("--sample-seed", seed, "Shift the sampler's sequence (an independent reference: tools/bench --vs-cycles)");
    std::string error_image, error_reference;
    app.add_option("--image-error", error_image, "Instead: this image's error against --against (a JSON line)");
    app.add_option("--against", error_reference, "--image-error: the reference image");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {  // bad options: exit 2 (--help: 0)
        const int rc = app.exit(e);
        return rc == 0 ? 0 : 2;
    }
    if (truth) return kao::run_with_exit_codes("kao_bench", [&] { return kao::run_expression_truth(t); });
    if (edit) return kao::run_edit_latency(edit_options);
    if (!likeness_files.empty()) {
        likeness.face = likeness_files[0];
        likeness.reference = likeness_files[1];
        if (app.count("--out")) likeness.out = out;
        return kao::run_with_exit_codes("kao_bench", [&] { return kao::run_likeness(likeness); });
    }
    if (!face_path.empty()) return bench_face(face_path, rebuilds);
    if (preview) {
        if (app.count("--width") == 0) width = 960;
        if (app.count("--height") == 0) height = 540;
        return kao::run_with_exit_codes("kao_bench", [&] { return bench_preview(app.count("shot") ? shot_path : "scenes/demo/face.json", frame, preview_frames, width, height, app.count("--out") ? out : std::string()); });
    }
    if (animated) return bench_animated(shot_path == "scenes/demo/shot.json" ? "scenes/demo/face.json" : shot_path);
    if (!error_image.empty())
        return kao::run_with_exit_codes("kao_bench", [&] {
            const kao::ImageError e = kao::image_error(error_image, error_reference);
            std::cout << nlohmann::json{{"image", error_image}, {"reference", error_reference},
                                        {"squared_error", e.squared_error}, {"reference_square", e.reference_square},
                                        {"values", e.values}, {"relative_mse", e.relative_mse()}}
                             .dump()
                      << std::endl;
            return 0;
        });
    try {
        const kao::Stopwatch load_clock;
        kao::DecodedPhotos photos;
        kao::Shot shot = kao::load_shot(shot_path, photos);
        shot.format.width = width;
        shot.format.height = height;
        if (preview_fast) kao::make_preview_fast(shot.settings);
        shot.settings.sample_seed = seed;
        if (frame == 0) frame = (shot.frame_start + shot.frame_end) / 2;
        const double load = load_clock.seconds();
        if (sample_counts.empty()) sample_counts = {preview_fast ? shot.settings.samples : samples};  // the preview: 1
        for (size_t k = 0; k < sample_counts.size(); ++k) {
            // One JSON line per count; each its own binding, as kao render's start-up makes it.
            shot.settings.samples = sample_counts[k];
            const std::string path = out_dir.empty() ? out : out_dir + "/kao_" + std::to_string(sample_counts[k]) + "spp.exr";
            nlohmann::json j = bench_frame(shot, photos, shot_path, frame, path, load, FrameBenchRays{camera_rays, !no_ceiling});
            if (k == 0 && !cycles_dir.empty()) {
                const kao::ShotBinding bound = kao::bind_shot(shot, photos);
                const kao::CyclesExport e = kao::export_cycles_scene(shot, frame, bound.shaders.per_surface(), cycles_dir);
                j["cycles_export"] = {{"dir", cycles_dir}, {"triangles", e.triangles}, {"vertices", e.vertices}};
            }
            std::cout << j.dump() << std::endl;
        }
    } catch (const std::exception& e) {
        std::cerr << "kao_bench: " << e.what() << std::endl;
        return 2;
    }
    return 0;
}
