// kao_bench: renders one frame of a shot at 1920x1080 and prints one JSON line with the seconds
// per stage (load, tessellate, BVH build, trace+shade, write), triangles, rays, rays per second
// and peak RSS. tools/bench runs it beside the Embree-alone ceiling (../shared/bench/embree-limit).
// --sample-counts renders the frame at several counts (a line each; tools/bench --vs-cycles);
// --image-error IMAGE --against REF gives one frame's error against another (image_error.h).
// Its other modes: --face (kao build's stages, rebuilds), --animated (an animated shot's frames),
// --expression-truth (the expression library against the head model's truth: expression_truth.h).
#include "batch/atomic_output.h"
#include "cycles_scene.h"
#include "expression_truth.h"
#include "image_error.h"
#include "base/exit_codes.h"
#include "face/face_surface.h"
#include "face/neutral_input.h"
#include "expression/expression.h"
#include "io/expression_file.h"
#include "io/head_model_file.h"
#include "io/exr_writer.h"
#include "io/face_file.h"
#include "batch/shot_binding.h"
#include "io/shot_file.h"
#include "render/frame_renderer.h"
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <chrono>
#include <algorithm>
#include <cstdio>
#include <iostream>

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// --face: kao build's stages, repeated rebuilds after moving one point, and as many rebuilds with
// every expression of the ARKit library at weight 0.3, timed as an animated frame's (the blend,
// posed_input and build_face_surface: scene/shot.cpp) [S5.3].
int bench_face(const std::string& face_path, int rebuilds) {

    // The face build: load + S4.3 once, then the S3 build as every animated frame will run it.
    using clock = Clock;
    const auto t0 = clock::now();
    const kao::FaceDescription face = kao::load_face_file(face_path);
    const kao::PhotoReconstruction rec = kao::reconstruct_points(face.photos, face.path);
    const auto t1 = clock::now();
    kao::shared_head_model();  // loaded once per process: timed apart from the fit
    const auto t1m = clock::now();
    const kao::FaceBuildInput first = kao::neutral_input(face, rec, kao::face_head(face, rec));
    const auto t1f = clock::now();
    const kao::FaceSurface neutral = kao::build_face_surface(first);
    const auto t2 = clock::now();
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
        const auto a = clock::now();
        s = kao::build_face_surface(in);
        times.push_back(std::chrono::duration<double>(clock::now() - a).count());
        const auto b = clock::now();
        std::vector<kao::WeightedExpression> blend;
        for (const kao::Expression& e : arkit) blend.push_back({&e, 0.3});
        const kao::FaceBuildInput posed = kao::posed_input(kao::neutral_input(face, rec, first.head), neutral, blend);
        all_weights_decode.push_back(std::chrono::duration<double>(clock::now() - b).count());
        s = kao::build_face_surface(posed);
        all_weights.push_back(std::chrono::duration<double>(clock::now() - b).count());
    }
    std::sort(times.begin(), times.end());
    std::sort(all_weights.begin(), all_weights.end());
    std::sort(all_weights_decode.begin(), all_weights_decode.end());
    const double neutral_median = times[times.size() / 2], all_median = all_weights[all_weights.size() / 2];
    nlohmann::json j = {{"face", face_path},
                {"load_and_reconstruct_seconds", std::chrono::duration<double>(t1 - t0).count()},
                {"head_model_load_seconds", std::chrono::duration<double>(t1m - t1).count()},
                {"head_fit_seconds", std::chrono::duration<double>(t1f - t1m).count()},
                {"first_build_seconds", std::chrono::duration<double>(t2 - t1f).count()},
                {"fit_and_build_seconds", std::chrono::duration<double>(t2 - t1m).count()},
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
            const auto t0 = Clock::now();
            const kao::FaceBuildInput in = kao::posed_input(kao::neutral_input(face), *face.neutral, a.blend_at(frame));
            decode.push_back(seconds_since(t0));
            const auto t1 = Clock::now();
            const kao::FaceSurface posed = kao::build_face_surface(in);
            rebuild.push_back(seconds_since(t1));
            const auto t2 = Clock::now();
            const kao::FacePatches patches = posed.patches(false);  // the reference is the neutral's
            assemble.push_back(seconds_since(t2));
            total.push_back(seconds_since(t0));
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

// One frame of `shot` rendered at its samples and written to `out`: the JSON line of tools/bench.
nlohmann::json bench_frame(const kao::Shot& shot, kao::DecodedPhotos& photos, const std::string& shot_path, int frame,
                           const std::string& out, double load) {
    const kao::ShotBinding bound = kao::bind_shot(shot, photos);  // kao render's start-up
    const std::unique_ptr<kao::FrameRenderer> renderer = bound.renderer();
    const kao::FrameResult r = renderer->render(frame);
    const auto t0 = std::chrono::steady_clock::now();
    kao::ExrMetadata meta;
    meta.rate = shot.rate;
    meta.world_to_camera = r.world_to_camera;
    meta.world_to_ndc = r.world_to_ndc;
    kao::write_exr(out, r.film, meta, kao::ExrCompression::Zip);
    const double write = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    const size_t covered = covered_pixels(r.film);
    const double total = load + r.seconds.evaluate + r.seconds.tessellate + r.seconds.bvh + r.seconds.trace + write;
    return {{"shot", shot_path}, {"frame", frame}, {"width", shot.format.width}, {"height", shot.format.height},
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
    app.add_flag("--expression-truth", truth,
                 "Instead: the ARKit library against the head model's own motion on seeded identities (JSON on stdout)");
    app.add_option("--seed", t.seed, "--expression-truth: the identities' seed (std::mt19937_64)");
    app.add_option("--heads", t.heads, "--expression-truth: how many identities")->check(CLI::Range(1, 1000));
    app.add_option("--expressions", t.only, "--expression-truth: only these of the library (names)")->delimiter(',');
    app.add_option("--library", t.library, "--expression-truth: the expression library folder (default scenes/expressions/arkit)");
    app.add_option("--keep", t.keep, "--expression-truth: keep the identities' photographs in this folder");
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
    if (!face_path.empty()) return bench_face(face_path, rebuilds);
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
        auto t0 = std::chrono::steady_clock::now();
        kao::DecodedPhotos photos;
        kao::Shot shot = kao::load_shot(shot_path, photos);
        shot.format.width = width;
        shot.format.height = height;
        shot.settings.sample_seed = seed;
        if (frame == 0) frame = (shot.frame_start + shot.frame_end) / 2;
        const double load = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (sample_counts.empty()) sample_counts = {samples};
        for (size_t k = 0; k < sample_counts.size(); ++k) {
            // One JSON line per count; each its own binding, as kao render's start-up makes it.
            shot.settings.samples = sample_counts[k];
            const std::string path = out_dir.empty() ? out : out_dir + "/kao_" + std::to_string(sample_counts[k]) + "spp.exr";
            nlohmann::json j = bench_frame(shot, photos, shot_path, frame, path, load);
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
