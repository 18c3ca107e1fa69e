// Face inspection: overlays drawn into the photos; renders through the normal frame pipeline.
#include "inspection/face_inspection.h"
#include <algorithm>
#include <map>
#include "inspection/image_drawing.h"
#include "inspection/inspection_views.h"
#include "inspection/turntable.h"
#include "io/png_output.h"
#include "shaders/photo_projection.h"
#include "surface/bicubic_comparison.h"
#include "surface/silhouette.h"
#include <cmath>
#include <filesystem>

namespace kao {

namespace {

// The skin's patches (without the mouth's interior): as photographed (the outline over the photos)
// or as posed.
std::vector<BiquarticPatch> skin_patches(const FaceSurface& s, bool photographed) {
    FacePatches p = s.patches();
    std::vector<BiquarticPatch> skin = photographed ? std::move(p.reference) : std::move(p.patches);
    skin.resize(s.skin_patch_count());
    return skin;
}

const Vec3f kBorderColour(0.1f, 0.6f, 1.0f), kPointColour(1.0f, 0.15f, 0.1f), kOutlineColour(1.0f, 0.85f, 0.0f),
    kHeadOutlineColour(0.0f, 0.9f, 0.9f);

// Where a surface point is on one photo.
Vec2d photo_pixel(const PhotoMapping& m, bool front, const Vec3d& p) { return front ? m.front_pixel(p) : m.side_pixel(p); }

// The direction each photo's parallel camera looks from (toward it from the head).
Vec3d photo_view(const PhotoMapping& m, bool front) { return front ? Vec3d(0, 0, 1) : Vec3d(m.side_sign < 0 ? 1 : -1, 0, 0); }

void draw_points(Image& img, const FaceInstance& face, bool front) {
    const auto& points = front ? face.description().photos.front.points : face.description().photos.side.points;
    for (const auto& [name, p] : points) draw_disc(img, p, 3.0, kPointColour);
}

// [S4.2, Fig. 16] The surface's outline as the photo's camera sees it: where the normal is
// perpendicular to the view, drawn over the photo to compare with the photographed outline.
void draw_outline(Image& img, const FaceSurface& s, const FaceInstance& face, bool front) {
    const PhotoMapping& m = face.reconstruction().mapping;
    for (const SilhouetteSegment& seg : silhouette_segments(skin_patches(s, true), photo_view(m, front)))
        draw_line(img, photo_pixel(m, front, seg.a), photo_pixel(m, front, seg.b), 2.0, kOutlineColour);
}

// The fitted head model's outline as the photo's camera sees it: its mesh edges between a
// triangle facing the camera and one facing away.
void draw_head_outline(Image& img, const FittedHeadMesh& head, const FaceInstance& face, bool front) {
    if (!head.vertices || !head.triangles || head.vertices->empty()) return;
    const PhotoMapping& m = face.reconstruction().mapping;
    const Vec3d view = photo_view(m, front);
    const std::vector<Vec3d>& v = *head.vertices;
    std::map<std::pair<int, int>, bool> first_facing;  // edge -> whether its first triangle faces the camera
    for (const auto& t : *head.triangles) {
        const bool facing = (v[size_t(t[1])] - v[size_t(t[0])]).cross(v[size_t(t[2])] - v[size_t(t[0])]).dot(view) > 0;
        for (int e = 0; e < 3; ++e) {
            const int a = t[size_t(e)], b = t[size_t((e + 1) % 3)];
            const auto key = std::minmax(a, b);
            const auto [it, inserted] = first_facing.emplace(key, facing);
            if (!inserted && it->second != facing)
                draw_line(img, photo_pixel(m, front, v[size_t(a)]), photo_pixel(m, front, v[size_t(b)]), 1.5, kHeadOutlineColour);
        }
    }
}

// [Fig. 6/9] The patch borders of the part of the surface that faces the front photo's camera
// (u = 0.5 is the front midline; a border is drawn where u is within about 87 degrees of it).
void draw_patch_layout(Image& img, const FaceSurface& s, const FaceInstance& face) {
    const PhotoMapping& m = face.reconstruction().mapping;
    const auto& bu = s.fine.u().breaks();
    const auto& bw = s.fine.w().breaks();
    for (int pass = 0; pass < 2; ++pass) {
        const auto& along = pass == 0 ? bu : bw;
        const auto& across = pass == 0 ? bw : bu;
        for (double c : across)
            for (size_t k = 0; k + 1 < along.size(); ++k)
                for (int t = 0; t < 4; ++t) {  // each border span as four straight pieces
                    const double a0 = along[k] + (along[k + 1] - along[k]) * t / 4.0, a1 = along[k] + (along[k + 1] - along[k]) * (t + 1) / 4.0;
                    const Vec3d p0 = pass == 0 ? s.evaluate_photographed(a0, c) : s.evaluate_photographed(c, a0);
                    const Vec3d p1 = pass == 0 ? s.evaluate_photographed(a1, c) : s.evaluate_photographed(c, a1);
                    const double u = pass == 0 ? a0 : c;
                    if (std::cos(2 * kPi * (u - 0.5)) > 0.05) draw_line(img, m.front_pixel(p0), m.front_pixel(p1), 1.2, kBorderColour);
                }
    }
}

// A copy of the photo to draw into.
Image photo_of(const FaceInstance& face, bool front, DecodedPhotos& photos) {
    return *photos.image(front ? face.description().photos.front : face.description().photos.side);
}

// [Fig. 11/19] The face with its photos projected back, as a shot renders it; with `skin`, the
// skin shows that projection instead.
void render_view(const std::string& path, const FaceInstance& face, const FaceSurface& s, const Vec3d& dir,
                 DecodedPhotos& photos, std::shared_ptr<const PhotoProjection> skin = nullptr) {
    const Shot view = view_shot(face, s, points_centre(s), dir, 1.6);
    write_png(path, render_face_view(view, face, s, SkinShading::Photo, photos, std::move(skin)));  // the photos as they are
}

// [S4.8] Which photo each part of the skin reads: the face's own photo choice over a red front
// photo and a green side photo (a blend is their mix).
std::shared_ptr<const PhotoProjection> photo_choice_colours(const FaceInstance& face, const FaceSurface& s) {
    auto solid = [](const Vec3f& c) {
        auto img = std::make_shared<Image>();
        img->width = img->height = 1;
        img->rgb = {c.x, c.y, c.z};
        return ProjectedPhoto{img, {}};
    };
    auto choice = std::make_shared<const PhotoChoice>(choose_photos(photographed_skin(s), face.description().params.texture));
    return std::make_shared<const PhotoProjection>(solid(Vec3f(0.8f, 0.05f, 0.02f)), solid(Vec3f(0.05f, 0.6f, 0.1f)),
                                                   face.reconstruction().mapping, face.transform.inverse(), choice);
}

// The fitted head's triangles in the world, with area-weighted vertex normals.
PropMesh fitted_head_mesh(const FittedHeadMesh& head, const FaceInstance& face) {
    PropMesh m;
    for (const Vec3d& v : *head.vertices) m.positions.push_back(to_float(transform_point(face.transform, v)));
    m.normals.assign(m.positions.size(), Vec3f(0.0f));
    for (const auto& t : *head.triangles) {
        const Vec3f n = (m.positions[size_t(t[1])] - m.positions[size_t(t[0])]).cross(m.positions[size_t(t[2])] - m.positions[size_t(t[0])]);
        for (int k : t) {
            m.normals[size_t(k)] += n;
            m.indices.push_back(uint32_t(k));
        }
    }
    for (Vec3f& n : m.normals) n = n.length() > 0 ? n.normalized() : Vec3f(0, 0, 1);
    return m;
}

// [S3.5, Fig. 12] Patches in the face's place with reflection lines, unlit. Framed closer than the
// photo renders, so the face's small patches (and a G1 build's kinks at their borders) are large
// enough to see; more samples, as the stripes are fine.
void render_zebra(const std::string& path, const FaceInstance& face, const FaceSurface& s,
                  std::vector<BiquarticPatch> patches, const Vec3d& dir) {
    Shot shot = view_shot(face, s, face_centre(s), dir, 1.0);
    shot.settings.samples = 16;
    write_png(path, render_zebra_view(std::move(shot), face, std::move(patches)), kInspectionBackground);
}

}  // namespace

void write_face_renders(const std::string& dir, const FaceInstance& face, const FaceSurface& s, DecodedPhotos& photos) {
    namespace fs = std::filesystem;
    fs::create_directories(dir);
    render_view((fs::path(dir) / "model_front.png").string(), face, s, Vec3d(0, 0, 1), photos);
    render_view((fs::path(dir) / "model_three_quarter.png").string(), face, s, kThreeQuarterView, photos);
}

void write_face_inspection(const std::string& dir, const FaceInstance& face, const FaceSurface& s, DecodedPhotos& photos,
                           const FittedHeadMesh& head) {
    namespace fs = std::filesystem;
    fs::create_directories(dir);
    auto out = [&](const char* name) { return (fs::path(dir) / name).string(); };
    for (bool front : {true, false}) {
        Image img = photo_of(face, front, photos);
        draw_head_outline(img, head, face, front);
        draw_outline(img, s, face, front);
        draw_points(img, face, front);
        write_png(out(front ? "front_points.png" : "side_points.png"), img);
    }
    Image layout = photo_of(face, true, photos);
    draw_patch_layout(layout, s, face);
    draw_points(layout, face, true);
    write_png(out("front_patches.png"), layout);

    const double side = face.reconstruction().mapping.side_sign;
    render_view(out("model_front.png"), face, s, Vec3d(0, 0, 1), photos);
    render_view(out("model_side.png"), face, s, Vec3d(side > 0 ? -1 : 1, 0, 0.0001), photos);
    render_view(out("model_three_quarter.png"), face, s, kThreeQuarterView, photos);
    render_view(out("model_top.png"), face, s, Vec3d(0, 1, 0.05), photos);
    // From below the chin: the neck's end is closed skin, never the inside of the head.
    render_view(out("model_below.png"), face, s, Vec3d(0, -1, 0.35), photos);
    // Where the side photo is stretched most [S4.8]: the back of the head and the neck, and the
    // side the side photo does not show (its colours mirrored from the shown side).
    render_view(out("model_back.png"), face, s, Vec3d(0, 0.15, -1), photos);
    render_view(out("model_far_side.png"), face, s, Vec3d(side > 0 ? 1 : -1, 0, 0.0001), photos);
    const auto choice = photo_choice_colours(face, s);
    render_view(out("photo_choice.png"), face, s, kThreeQuarterView, photos, choice);
    render_view(out("photo_choice_back.png"), face, s, Vec3d(-0.7, 0.25, -0.7), photos, choice);

    const std::vector<BiquarticPatch> c2 = skin_patches(s, false);
    std::vector<BiquarticPatch> g1;
    for (const BiquarticPatch& p : c2) g1.push_back(bicubic_comparison(p));
    render_zebra(out("zebra_c2.png"), face, s, c2, kThreeQuarterView);
    if (head.vertices && head.triangles) {  // the fitted head's own reflection lines, to compare
        Shot shot = view_shot(face, s, face_centre(s), kThreeQuarterView, 1.0);
        shot.settings.samples = 16;
        write_png(out("zebra_fitted_head.png"), render_zebra_view(std::move(shot), fitted_head_mesh(head, face)),
                  kInspectionBackground);
    }
    render_zebra(out("zebra_g1_bicubic.png"), face, s, std::move(g1), kThreeQuarterView);
    write_turntable(out("turntable.png"), face, s, photos);
}

}  // namespace kao
