// `kao build`: face file -> S4.3 reconstruction -> S3 build -> measurements -> report.
#include "cli/build_command.h"
#include "base/warnings.h"
#include "cli/built_face.h"
#include "cli/json_output.h"
#include "cli/outline_figures.h"
#include "face/opening_corners.h"
#include "face/seam_borders.h"
#include "inspection/face_inspection.h"
#include "io/gltf_mesh.h"
#include "io/head_model_file.h"
#include "io/patches_file.h"
#include "inspection/reference_heat.h"
#include "render/reference_figures.h"
#include "surface/continuity.h"
#include <nlohmann/json.hpp>
#include <algorithm>
#include <iostream>

namespace kao {

void add_build_options(CLI::App& cmd, BuildRequest& r) {
    cmd.add_option("face", r.face_path, "Face file (face.json)")->required();
    cmd.add_option("--report", r.report_path, "Write the build report (JSON) here");
    cmd.add_option("--patches-out", r.patches_out, "Write the built patch network (JSON) here");
    cmd.add_option("--reference-mesh", r.reference_mesh, "A mesh (glTF/GLB) to measure the surface against");
    cmd.add_option("--inspect", r.inspect_dir, "Write inspection images into this folder");
    cmd.add_flag("--analytic-shape", r.analytic_shape,
                 "Build the global shape from S3.1's analytic profiles (the paper's method) instead of the fitted head model, for comparison");
    cmd.add_flag("--snap-outline", r.snap_outline,
                 "Pull the surface's outline onto the photos' silhouettes (plain backgrounds) [S4.2]");
}

namespace {

nlohmann::json vec(const Vec3d& v) { return {v.x, v.y, v.z}; }

// The --report contract (README: kao build).
nlohmann::json build_report(const BuiltFace& b, const PatchNetwork& net, double width) {
    const ContinuityMeasure cont = measure_continuity(net, width, g1_corner_edges(b.surface().openings, b.surface().fine));
    const SeamBorders seams = seam_borders(b.surface(), net);
    double max_residual = 0;
    nlohmann::json points = nlohmann::json::object();
    for (const FeatureFit& f : b.surface().fits) {
        max_residual = std::max(max_residual, f.residual / width);
        points[f.name] = {{"target", vec(f.target)}, {"surface", vec(f.on_surface)}, {"known_axes", f.known},
                          {"residual", f.residual / width}};
    }
    const Eyeball* e = b.surface().eyes;
    return {
        {"face", b.face().description.path},
        {"face_width", b.surface().face_width},
        {"feature_points", b.surface().fits.size()},
        {"patches", net.size()},
        {"max_feature_residual", max_residual},
        {"c2_borders", cont.shared_borders},
        {"g1_borders", cont.g1_borders},
        {"max_g1_tangent_gap", cont.max_g1_tangent_gap},
        {"max_position_gap", cont.max_position_gap / width},
        {"max_tangent_gap", cont.max_tangent_gap},
        {"max_curvature_gap", cont.max_curvature_gap},
        {"open_borders", seams.open},
        {"seam_borders", seams.seams},
        {"eye_interference_samples", e[0].interference_samples + e[1].interference_samples + b.surface().eye_interference_samples},
        {"mouth_interference_samples", b.surface().mouth.interference_samples},
        {"teeth_interference_samples", b.surface().mouth.teeth_interference_samples},
        {"eyes", {{"l", {{"center", vec(e[0].center)}, {"radius", e[0].radius}}},
                  {"r", {{"center", vec(e[1].center)}, {"radius", e[1].radius}}}}},
        {"build_seconds", b.seconds},
        {"photo_fit", {{"a", b.face().reconstruction.a}, {"b", b.face().reconstruction.b}}},
        {"points", points},
    };
}

}  // namespace

int build_command(const BuildRequest& r) {
    DecodedPhotos photos;  // each photo decoded once: the build's silhouettes, the inspection's images
    const BuiltFace b = build_face(r.face_path, photos, r.snap_outline, !r.analytic_shape);
    for (const std::string& w : b.face().warnings) warn({b.face().description.path, "", w});
    const FacePatches fp = b.surface().patches();
    const PatchNetwork net(fp.patches);
    const double width = b.surface().face_width > 0 ? b.surface().face_width : 1.0;
    nlohmann::json report = build_report(b, net, width);
    const OutlineFigures outline = outline_figures(b, photos);
    report["front_outline_p95"] = outline.front.p95;
    report["side_outline_p95"] = outline.side.p95;
    if (!r.reference_mesh.empty()) {
        const size_t skin = b.surface().skin_patch_count();
        // The skin as the photos show it (before the face file's lids and lips pose it): what
        // the photographed head, and so the reference, is.
        const PatchNetwork skin_net(std::vector<BiquarticPatch>(fp.reference.begin(), fp.reference.begin() + long(skin)));
        const TexturedMesh ref = load_gltf_mesh(r.reference_mesh);
        const ReferenceFigures rf = reference_figures(ref.positions, ref.normals, ref.indices, b.surface().fine, skin_net, width);
        report["reference_mean_distance"] = rf.mean;
        report["reference_p95_distance"] = rf.p95;
        report["reference_points"] = rf.points;
        std::cout << "against " << r.reference_mesh << ": mean distance " << rf.mean << ", p95 " << rf.p95
                  << " of the face width over " << rf.points << " points" << std::endl;
    }
    std::cout << b.face().description.path << ": " << b.face().description.name << ": " << b.surface().fits.size() << " feature points, " << net.size()
              << " patches, face width " << b.surface().face_width << ", max residual "
              << report["max_feature_residual"].get<double>() << " of the face width, built in " << b.seconds << " s"
              << std::endl;
    std::cout << "outline against the photos' silhouettes: front p95 " << outline.front.p95 << ", side p95 "
              << outline.side.p95 << " of the face width" << std::endl;
    if (!r.report_path.empty()) write_json(r.report_path, report);
    if (!r.inspect_dir.empty()) {
        const std::shared_ptr<const HeadModel> model = b.record.fit.vertices.empty() ? nullptr : shared_head_model();
        const FittedHeadMesh head{&b.record.fit.vertices, model ? &model->triangles : nullptr};
        write_face_inspection(r.inspect_dir, b.instance, b.surface(), photos, head);
        if (!r.reference_mesh.empty()) write_reference_heat(r.inspect_dir, b.instance, b.surface(), r.reference_mesh);
        std::cout << "inspection images in " << r.inspect_dir << std::endl;
    }
    if (!r.patches_out.empty())
        write_json(r.patches_out, patches_json(net, fp.part, g1_corner_edges(b.surface().openings, b.surface().fine)));
    return 0;
}

}  // namespace kao
