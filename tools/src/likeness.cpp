// The likeness bench: a face and its true head rendered through the same cameras, their normals
// compared pixel by pixel (likeness.h).
#include "likeness.h"
#include "base/error.h"
#include "base/exit_codes.h"
#include "batch/shot_binding.h"
#include "face/face_layout.h"
#include "face/face_surface.h"
#include "face/neck_end.h"
#include "face/neutral_input.h"
#include "inspection/inspection_views.h"
#include "io/face_file.h"
#include "io/face_from_file.h"
#include "io/gltf_mesh.h"
#include "face/head_fit.h"
#include "face/head_model.h"
#include "io/head_model_file.h"
#include "io/png_output.h"
#include "image/film_crop.h"
#include "render/reference_head.h"
#include <nlohmann/json.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

namespace kao {

const std::vector<LikenessCamera>& likeness_cameras() {
    static const std::vector<LikenessCamera> cameras = {
        {"front", 0, 0},      {"front_left", 45, 0}, {"left", 90, 0},    {"back_left", 135, 0},
        {"back", 180, 0},     {"back_right", 225, 0}, {"right", 270, 0}, {"front_right", 315, 0},
        {"below", 0, -35},    {"above", 0, 45},
    };
    return cameras;
}

const char* likeness_region_name(LikenessRegion r) {
    switch (r) {
    case LikenessRegion::Face: return "face";
    case LikenessRegion::Ears: return "ears";
    case LikenessRegion::Skull: return "skull";
    case LikenessRegion::Neck: return "neck";
    }
    return "";
}

namespace {

constexpr double kOverDeg = 30.0;    // the "more than 30 degrees off"
constexpr double kFrameHeight = 1.5;  // each view's frame, in vertex-to-menton heights

// The face as its photos show it: the lids and lips as photographed (a face file may open them).
FaceSurface as_photographed(FaceSurface s) {
    s.fine = s.fine_photographed;
    s.openings = s.photographed;
    return s;
}

// The skin's normal at (u, w), by central differences (for the reference check only).
Vec3d skin_normal(const FaceSurface& s, const Vec2d& uw) {
    const double h = 1e-4;
    const Vec3d du = s.evaluate(uw.x + h, uw.y) - s.evaluate(uw.x - h, uw.y);
    const Vec3d dw = s.evaluate(uw.x, std::min(1.0, uw.y + h)) - s.evaluate(uw.x, std::max(0.0, uw.y - h));
    Vec3d n = dw.cross(du);
    return n.length() > 0 ? n.normalized() : Vec3d(0, 0, 1);
}

// One view's renders: the normal, position and part of every display pixel.
struct ViewFilm {
    int width = 0, height = 0;
    std::vector<float> normal, position, part;
};

ViewFilm view_film(const Shot& shot, DecodedPhotos& photos) {
    const ShotBinding bound = bind_shot(shot, photos);
    const Film film = crop_to_display(bound.renderer()->render(1).film);
    return {film.width, film.height, film.normal, film.position, film.part};
}

// What the two renders of one view are, pixel by pixel, and their figures.
struct ViewComparison {
    LikenessView figures;
    std::vector<double> angles;  // degrees, at the compared pixels
    std::vector<Vec3d> at;       // and the face's point there
    size_t both = 0, either = 0; // pixels where both renders show the head, and either does
    Image picture;               // kao's normals | the reference's | the angle between them
};

Vec3f normal_colour(const float* n) { return Vec3f(0.5f + 0.5f * n[0], 0.5f + 0.5f * n[1], 0.5f + 0.5f * n[2]); }

// 0 degrees dark blue through green and yellow to red at 30; beyond 30 magenta.
Vec3f angle_colour(double deg) {
    if (deg > kOverDeg) return Vec3f(1.0f, 0.0f, 1.0f);
    const float t = float(deg / kOverDeg);
    const Vec3f stops[4] = {{0.02f, 0.02f, 0.25f}, {0.0f, 0.6f, 0.1f}, {1.0f, 0.9f, 0.0f}, {1.0f, 0.0f, 0.0f}};
    const float x = t * 3.0f;
    const int k = std::min(2, int(x));
    return stops[k] * (1.0f - (x - float(k))) + stops[k + 1] * (x - float(k));
}

void set_pixel(Image& img, int x, int y, const Vec3f& c) {
    float* p = &img.rgb[3 * (size_t(y) * size_t(img.width) + size_t(x))];
    p[0] = c.x, p[1] = c.y, p[2] = c.z;
}

// The figures of a list of angles.
void angle_figures(std::vector<double> angles, LikenessView& v) {
    v.compared = angles.size();
    if (angles.empty()) return;
    std::sort(angles.begin(), angles.end());
    auto at = [&](double q) { return angles[std::min(angles.size() - 1, size_t(q * double(angles.size())))]; };
    v.normal_angle_p50_deg = at(0.5);
    v.normal_angle_p95_deg = at(0.95);
    v.normal_over_30_deg_fraction =
        double(angles.end() - std::upper_bound(angles.begin(), angles.end(), kOverDeg)) / double(angles.size());
}

// `skin_only`: compare only where the face's render shows skin (kao's build: not its eyeballs,
// teeth or mouth).
ViewComparison compare_view(const ViewFilm& face, const ViewFilm& ref, const NeckRing& ring, bool skin_only) {
    ViewComparison c;
    const int w = face.width, h = face.height;
    c.picture = Image{3 * w, h, std::vector<float>(size_t(9) * size_t(w) * size_t(h), 0.18f)};
    size_t& both = c.both;
    size_t& either = c.either;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * size_t(w) + size_t(x);
            auto above = [&](const ViewFilm& f) {
                const float* p = &f.position[3 * i];
                return f.part[i] != float(FramePart::None) && ring.height(Vec3d(p[0], p[1], p[2])) > 0;
            };
            const bool in_face = above(face), in_ref = above(ref);
            both += in_face && in_ref;
            either += in_face || in_ref;
            const float *nf = &face.normal[3 * i], *nr = &ref.normal[3 * i];
            // Below the ring the pictures show each surface darkened: seen, not compared.
            if (face.part[i] != float(FramePart::None)) set_pixel(c.picture, x, y, normal_colour(nf) * (in_face ? 1.0f : 0.45f));
            if (ref.part[i] != float(FramePart::None)) set_pixel(c.picture, w + x, y, normal_colour(nr) * (in_ref ? 1.0f : 0.45f));
            if (!in_face || !in_ref || (skin_only && face.part[i] != float(FramePart::Skin))) continue;
            const double dot = std::clamp(double(nf[0] * nr[0] + nf[1] * nr[1] + nf[2] * nr[2]), -1.0, 1.0);
            const double deg = degrees(std::acos(dot));
            c.angles.push_back(deg);
            c.at.push_back(Vec3d(face.position[3 * i], face.position[3 * i + 1], face.position[3 * i + 2]));
            set_pixel(c.picture, 2 * w + x, y, angle_colour(deg));
        }
    c.figures.mask_iou = either ? double(both) / double(either) : 0.0;
    angle_figures(c.angles, c.figures);
    return c;
}

// Which region a point of the face is in (LikenessRegion).
struct RegionMap {
    Vec3d tragion[2];
    double ear_reach2, hairline_y, menton_y, tragion_z;
    explicit RegionMap(const FaceSurface& s)
        : tragion{s.fit("t_l")->on_surface, s.fit("t_r")->on_surface},
          ear_reach2((0.3 * s.face_width) * (0.3 * s.face_width)),
          hairline_y(s.fit("tr")->on_surface.y),
          menton_y(s.fit("me")->on_surface.y),
          tragion_z(0.5 * (tragion[0].z + tragion[1].z)) {}
    LikenessRegion of(const Vec3d& p) const {
        if ((p - tragion[0]).length2() < ear_reach2 || (p - tragion[1]).length2() < ear_reach2) return LikenessRegion::Ears;
        if (p.y < menton_y) return LikenessRegion::Neck;
        if (p.y < hairline_y && p.z > tragion_z) return LikenessRegion::Face;
        return LikenessRegion::Skull;
    }
};

struct LikenessScene {
    FaceInstance face;
    FaceSurface surface;  // as photographed
    Prop reference;
    // With LikenessOptions::surface other than "build": what is rendered in the face's place.
    std::vector<Surface> stand_in;
    Prop stand_in_mesh;
};

// A triangle mesh as a prop of one material, its normals area-weighted where none are given.
Prop mesh_prop(const std::string& file, std::vector<Vec3f> positions, std::vector<uint32_t> indices,
               std::vector<Vec3f> normals = {}) {
    if (normals.empty()) {
        normals.assign(positions.size(), Vec3f(0.0f));
        for (size_t t = 0; t + 2 < indices.size(); t += 3) {
            const Vec3f a = positions[indices[t]], b = positions[indices[t + 1]], c = positions[indices[t + 2]];
            const Vec3f n = (b - a).cross(c - a);
            for (int k = 0; k < 3; ++k) normals[indices[t + size_t(k)]] += n;
        }
        for (Vec3f& n : normals) n = n.length() > 0 ? n.normalized() : Vec3f(0, 0, 1);
    }
    Prop p;
    p.file = file;
    p.mesh.positions = std::move(positions);
    p.mesh.normals = std::move(normals);
    p.mesh.triangle_material.assign(indices.size() / 3, 0);
    p.mesh.indices = std::move(indices);
    PropMaterial m;
    m.name = file;
    p.materials = {m};
    return p;
}

LikenessScene likeness_scene(const LikenessOptions& o) {
    DecodedPhotos photos;
    FaceMakingRecord record;
    const std::shared_ptr<const MadeFace> made = face_from_file(o.face, photos, {}, &record);
    const FittedHead& fitted = record.fit;
    LikenessScene scene{FaceInstance(made->description.name, made), as_photographed(*made->neutral)};
    FaceInstance& f = scene.face;
    f.shown = std::make_shared<const FaceSurface>(scene.surface);
    if (o.surface == "net") {
        scene.stand_in = {Surface{"net", made->head->net.patches(), f.transform, {}}};
    } else if (o.surface == "fitted-head") {
        const std::shared_ptr<const HeadModel> model = shared_head_model();
        std::vector<Vec3f> positions;
        for (const Vec3d& v : fitted.vertices) positions.push_back(to_float(v));
        std::vector<uint32_t> indices;
        for (const auto& t : model->triangles)
            for (int k : t) indices.push_back(uint32_t(k));
        scene.stand_in_mesh = mesh_prop("fitted head", std::move(positions), std::move(indices));
    } else if (o.surface.rfind("mesh:", 0) == 0) {  // any mesh in the face's frame, to compare
        const TexturedMesh m = load_gltf_mesh(o.surface.substr(5));
        scene.stand_in_mesh = mesh_prop(o.surface.substr(5), m.positions, m.indices);
    } else if (o.surface != "build") {
        throw InputError("", "--surface", "expected build, net, fitted-head or mesh:FILE.glb, got " + o.surface);
    }
    const TexturedMesh mesh = load_gltf_mesh(o.reference);
    scene.reference = mesh_prop(o.reference, mesh.positions, mesh.indices, mesh.normals);
    // Is it a head in the face's place at all?
    std::vector<Vec3f> points, normals;
    for (const FeatureFit& fit : scene.surface.fits) {
        points.push_back(to_float(fit.on_surface));
        normals.push_back(to_float(skin_normal(scene.surface, face_layout().node.at(fit.name))));
    }
    const RayDevice device;
    const RayScene traced(device, traced_triangles(mesh.positions, mesh.normals, mesh.indices), {0});
    require_reference_head(o.reference, traced, points, normals, scene.surface.face_width);
    return scene;
}

}  // namespace

LikenessFigures measure_likeness(const LikenessOptions& o) {
    const LikenessScene scene = likeness_scene(o);
    const FaceSurface& s = scene.surface;
    const NeckRing ring = neck_ring(s.landmark_point("nk_f", true), s.landmark_point("nk_b", true),
                                    s.landmark_point("nk_l", true), s.landmark_point("nk_r", true));
    // The head's centre at eye height, between the crown and the neck's ring.
    Vec3d centre = points_centre(s);
    centre.y = 0.25 * (s.fit("en_l")->on_surface.y + s.fit("en_r")->on_surface.y + s.fit("ex_l")->on_surface.y +
                       s.fit("ex_r")->on_surface.y);
    DecodedPhotos photos;
    LikenessFigures out;
    std::vector<double> pooled, by_region[kLikenessRegions];
    const RegionMap regions(s);
    size_t both = 0, either = 0;
    if (!o.out.empty()) std::filesystem::create_directories(o.out);
    for (const LikenessCamera& cam : likeness_cameras()) {
        const double a = radians(cam.azimuth_deg), e = radians(cam.elevation_deg);
        const Vec3d dir(std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e));
        Shot view = view_shot(scene.face, s, centre, dir, kFrameHeight);
        view.format = Format{o.size, o.size, 1.0};
        view.settings.samples = 1;
        view.settings.aovs.normal = view.settings.aovs.position = view.settings.aovs.part = true;
        Shot face_view = view, ref_view = view;
        if (!scene.stand_in.empty()) face_view.surfaces = scene.stand_in;
        else if (!scene.stand_in_mesh.mesh.positions.empty()) face_view.props = {scene.stand_in_mesh};
        else face_view.faces = {scene.face};
        ref_view.props = {scene.reference};
        const ViewComparison c = compare_view(view_film(face_view, photos), view_film(ref_view, photos), ring,
                                              o.surface == "build");
        LikenessView v = c.figures;
        v.name = cam.name;
        out.per_view.push_back(v);
        pooled.insert(pooled.end(), c.angles.begin(), c.angles.end());
        for (size_t k = 0; k < c.angles.size(); ++k) by_region[int(regions.of(c.at[k]))].push_back(c.angles[k]);
        both += c.both;
        either += c.either;
        if (!o.out.empty()) write_png((std::filesystem::path(o.out) / ("likeness_" + cam.name + ".png")).string(), c.picture);
    }
    angle_figures(pooled, out.overall);
    for (int r = 0; r < kLikenessRegions; ++r) {
        out.region_share[r] = pooled.empty() ? 0.0 : double(by_region[r].size()) / double(pooled.size());
        angle_figures(by_region[r], out.per_region[r]);
        out.per_region[r].name = likeness_region_name(LikenessRegion(r));
    }
    out.overall.mask_iou = either ? double(both) / double(either) : 0.0;  // the views' pixels pooled
    out.overall.name = "all";
    return out;
}

int run_likeness(const LikenessOptions& o) {
    const LikenessFigures f = measure_likeness(o);
    auto view_json = [](const LikenessView& v) {
        return nlohmann::json{{"normal_angle_p50_deg", v.normal_angle_p50_deg},
                              {"normal_angle_p95_deg", v.normal_angle_p95_deg},
                              {"normal_over_30_deg_fraction", v.normal_over_30_deg_fraction},
                              {"mask_iou", v.mask_iou},
                              {"compared_pixels", v.compared}};
    };
    nlohmann::json j = view_json(f.overall);
    j["face"] = o.face;
    j["reference"] = o.reference;
    j["size"] = o.size;
    j["surface"] = o.surface;
    nlohmann::json views = nlohmann::json::object();
    for (const LikenessView& v : f.per_view) views[v.name] = view_json(v);
    j["per_view"] = views;
    nlohmann::json regions = nlohmann::json::object();
    for (int r = 0; r < kLikenessRegions; ++r) {
        nlohmann::json v = view_json(f.per_region[r]);
        v.erase("mask_iou");
        v["share_of_compared_pixels"] = f.region_share[r];
        regions[f.per_region[r].name] = v;
    }
    j["per_region"] = regions;
    std::cout << j.dump() << std::endl;
    return 0;
}

}  // namespace kao
