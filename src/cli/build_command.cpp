// `kao build`: face file -> S4.3 reconstruction -> S3 build -> measurements -> report.
#include "cli/build_command.h"
#include "io/head_model_file.h"
#include "cli/built_face.h"
#include "cli/json_output.h"
#include "cli/outline_figures.h"
#include "base/error.h"
#include "face/landmarks.h"
#include "face/photo_reconstruction.h"
#include "face/face_surface.h"
#include "face/opening_corners.h"
#include "io/face_file.h"
#include "inspection/face_inspection.h"
#include "inspection/reference_heat.h"
#include "io/image_input.h"
#include "io/photo_silhouette.h"
#include "io/gltf_mesh.h"
#include "face/face_layout.h"
#include "render/surface_distance.h"
#include "scene/camera_path.h"
#include "tessellate/dice.h"
#include <algorithm>
#include "surface/continuity.h"
#include <nlohmann/json.hpp>
#include <chrono>
#include <iostream>

namespace kao {

namespace {

nlohmann::json vec(const Vec3d& v) { return {v.x, v.y, v.z}; }

// The patch network as other tools read it: nets, neighbours, joins (`g1_edges`: the borders
// joined G1, the openings' corners [S3.4]; every other shared border is C2).
nlohmann::json patches_json(const PatchNetwork& net, const std::vector<FacePart>& parts,
                            const std::vector<EdgeRef>& g1_edges) {
    static const char* const kPartNames[] = {"skin", "cavity", "teeth"};
    std::vector<char> g1(net.borders().size(), 0);
    for (const EdgeRef& e : g1_edges) g1[net.border_of(e.patch, e.edge)] = 1;
    nlohmann::json patches = nlohmann::json::array();
    for (uint32_t p = 0; p < net.size(); ++p) {
        nlohmann::json cps = nlohmann::json::array();
        for (const Vec3d& c : net.patch(p).net()) cps.push_back(vec(c));
        nlohmann::json edges = nlohmann::json::array();
        for (int e = 0; e < 4; ++e) {
            const uint32_t bi = net.border_of(p, PatchEdge(e));
            const Border& b = net.borders()[bi];
            nlohmann::json edge = {{"join", b.collapsed ? "pole" : !b.shared ? "open" : g1[bi] ? "G1" : "C2"}};
            if (b.shared) {
                const EdgeRef& other = b.sides[0].patch == p && int(b.sides[0].edge) == e ? b.sides[1] : b.sides[0];
                edge["neighbour"] = other.patch;
                edge["neighbour_edge"] = int(other.edge);
                edge["reversed"] = b.reversed;
            }
            edges.push_back(edge);
        }
        patches.push_back({{"control_points", cps}, {"edges", edges}, {"part", kPartNames[int(parts[p])]}});
    }
    return {{"kao_patches", 1},
            {"control_point_index", "i + 5*j, i along u"},
            {"edge_order", {"w=0", "u=1", "w=1", "u=0"}},
            {"patches", patches}};
}

// --reference-mesh: distances from the reference's points to the built surface, over the part of
// the reference's outer skin that the face region covers (its hits on patches of the face region:
// from the hairline to the chin, 70 degrees either side of the midline), against the skin as
// photographed.
struct ReferenceFigures {
    double mean = 0, p95 = 0;
    size_t points = 0;
};

ReferenceFigures reference_distances(const std::string& mesh_path, const SplineSurface& s, const PatchNetwork& net,
                                     double face_width) {
    const TexturedMesh ref = load_gltf_mesh(mesh_path);
    // A fine, view-independent tessellation: a camera far away on the axis that sees the face
    // 2000 pixels wide, 2 pixel edges (a thousandth of the face width).
    DicingCamera cam;
    cam.world_to_camera = look_at_matrix(Vec3d(0, 0, 50 * face_width), Vec3d(0, 0, 0), 0).inverse();
    cam.focal_px = 50 * 2000;
    cam.width = cam.height = 2000;
    const RayDevice device;
    const RayScene scene(device, dice(net, cam, DicingRate{2.0, 1.0, 256}), std::vector<uint32_t>(net.size(), 0));
    const std::vector<PointDistance> d = distances_along_normals(scene, ref.positions, ref.normals, float(0.25 * face_width));
    // Only the reference's outer skin counts: a scan's inner sheets (behind closed lids, a mouth
    // bag) are no surface a face build has.
    const std::vector<char> outer = outer_vertices(device, ref.positions, ref.normals, ref.indices);
    const FaceLayout& layout = face_layout();
    const double w0 = layout.node.at("tr").y, w1 = layout.node.at("me").y;
    const auto& bu = s.u().breaks();
    const auto& bw = s.w().breaks();
    std::vector<double> inside;
    for (size_t k = 0; k < d.size(); ++k) {
        const PointDistance& p = d[k];
        if (p.distance < 0 || !outer[k]) continue;
        const int ku = int(p.patch) % s.u().spans(), kw = int(p.patch) / s.u().spans();
        const double u = 0.5 * (bu[size_t(ku)] + bu[size_t(ku + 1)]), w = 0.5 * (bw[size_t(kw)] + bw[size_t(kw + 1)]);
        if (std::abs(u - 0.5) <= 70.0 / 360.0 && w >= w0 && w <= w1) inside.push_back(p.distance / face_width);
    }
    ReferenceFigures f;
    f.points = inside.size();
    if (inside.empty()) return f;
    for (double x : inside) f.mean += x;
    f.mean /= double(inside.size());
    std::sort(inside.begin(), inside.end());
    f.p95 = inside[std::min(inside.size() - 1, size_t(0.95 * double(inside.size())))];
    return f;
}

}  // namespace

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

// The --report contract (README: kao build).
// The skin's seams [S3.4]: borders above a span that is an opening's lower side, and how many
// of them the network left open (a seam whose sides still coincide is joined).
std::pair<int, int> seam_borders(const FaceSurface& s, const PatchNetwork& net) {
    int seams = 0, open = 0;
    const int su = s.fine.u().spans();
    for (int kw = 1; kw < s.fine.w().spans(); ++kw)
        for (int ku = 0; ku < su; ++ku)
            if (is_seam_border(s.openings, s.fine, ku, kw)) {
                ++seams;
                open += !net.borders()[net.border_of(uint32_t(ku + su * kw), PatchEdge::W0)].shared;
            }
    return {seams, open};
}

nlohmann::json build_report(const BuiltFace& b, const PatchNetwork& net, double width) {
    const ContinuityMeasure cont = measure_continuity(net, width, g1_corner_edges(b.surface.openings, b.surface.fine));
    const auto [seams, open_seams] = seam_borders(b.surface, net);
    double max_residual = 0;
    nlohmann::json points = nlohmann::json::object();
    for (const FeatureFit& f : b.surface.fits) {
        max_residual = std::max(max_residual, f.residual / width);
        points[f.name] = {{"target", vec(f.target)}, {"surface", vec(f.on_surface)}, {"known_axes", f.known},
                          {"residual", f.residual / width}};
    }
    const Eyeball* e = b.surface.eyes;
    return {
        {"face", b.face.path},
        {"face_width", b.surface.face_width},
        {"feature_points", b.surface.fits.size()},
        {"patches", net.size()},
        {"max_feature_residual", max_residual},
        {"c2_borders", cont.shared_borders},
        {"g1_borders", cont.g1_borders},
        {"max_g1_tangent_gap", cont.max_g1_tangent_gap},
        {"max_position_gap", cont.max_position_gap / width},
        {"max_tangent_gap", cont.max_tangent_gap},
        {"max_curvature_gap", cont.max_curvature_gap},
        {"open_borders", open_seams},
        {"seam_borders", seams},
        {"eye_interference_samples", e[0].interference_samples + e[1].interference_samples + b.surface.eye_interference_samples},
        {"mouth_interference_samples", b.surface.mouth.interference_samples},
        {"teeth_interference_samples", b.surface.mouth.teeth_interference_samples},
        {"eyes", {{"l", {{"center", vec(e[0].center)}, {"radius", e[0].radius}}},
                  {"r", {{"center", vec(e[1].center)}, {"radius", e[1].radius}}}}},
        {"build_seconds", b.seconds},
        {"photo_fit", {{"a", b.rec.a}, {"b", b.rec.b}}},
        {"points", points},
    };
}

}  // namespace

int build_command(const BuildRequest& r) {
    DecodedPhotos photos;  // each photo decoded once: the build's silhouettes, the inspection's images
    const BuiltFace b = build_face(r.face_path, photos, r.snap_outline, !r.analytic_shape);
    for (const std::string& w : b.rec.warnings) std::cerr << "kao: warning: " << b.face.path << ": " << w << std::endl;
    const FacePatches fp = b.surface.patches();
    const PatchNetwork net(fp.patches);
    const double width = b.surface.face_width > 0 ? b.surface.face_width : 1.0;
    nlohmann::json report = build_report(b, net, width);
    const OutlineFigures outline = outline_figures(b);
    report["front_outline_p95"] = outline.front.p95;
    report["side_outline_p95"] = outline.side.p95;
    if (!r.reference_mesh.empty()) {
        const size_t skin = b.surface.skin_patch_count();
        // The skin as the photos show it (before the face file's lids and lips pose it): what
        // the photographed head, and so the reference, is.
        const PatchNetwork skin_net(std::vector<BiquarticPatch>(fp.reference.begin(), fp.reference.begin() + long(skin)));
        const ReferenceFigures rf = reference_distances(r.reference_mesh, b.surface.fine, skin_net, width);
        report["reference_mean_distance"] = rf.mean;
        report["reference_p95_distance"] = rf.p95;
        report["reference_points"] = rf.points;
        std::cout << "against " << r.reference_mesh << ": mean distance " << rf.mean << ", p95 " << rf.p95
                  << " of the face width over " << rf.points << " points" << std::endl;
    }
    std::cout << b.face.path << ": " << b.face.name << ": " << b.surface.fits.size() << " feature points, " << net.size()
              << " patches, face width " << b.surface.face_width << ", max residual "
              << report["max_feature_residual"].get<double>() << " of the face width, built in " << b.seconds << " s"
              << std::endl;
    std::cout << "outline against the photos' silhouettes: front p95 " << outline.front.p95 << ", side p95 "
              << outline.side.p95 << " of the face width" << std::endl;
    if (!r.report_path.empty()) write_json(r.report_path, report);
    if (!r.inspect_dir.empty()) {
        const std::shared_ptr<const HeadModel> model = b.head_fit.vertices.empty() ? nullptr : shared_head_model();
        const FittedHeadMesh head{&b.head_fit.vertices, model ? &model->triangles : nullptr};
        write_face_inspection(r.inspect_dir, face_instance(b), b.surface, photos, head);
        if (!r.reference_mesh.empty()) write_reference_heat(r.inspect_dir, face_instance(b), b.surface, r.reference_mesh);
        std::cout << "inspection images in " << r.inspect_dir << std::endl;
    }
    if (!r.patches_out.empty())
        write_json(r.patches_out, patches_json(net, fp.part, g1_corner_edges(b.surface.openings, b.surface.fine)));
    return 0;
}

}  // namespace kao
