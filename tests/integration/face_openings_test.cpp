// The openings as a camera sees them [S3.4, S4.5, S4.6]: on the demo face, a ray through an open
// eye meets the eyeball; rays into a parted mouth meet the oral cavity or the teeth, never the
// inside of the head; with the lids closed as photographed only the fissure shows.
#include "face/face_layout.h"
#include "face/face_surface.h"
#include "face/photo_reconstruction.h"
#include "io/face_file.h"
#include "render/ray_scene.h"
#include "scene/camera_path.h"
#include "tessellate/dice.h"
#include <gtest/gtest.h>
#include <memory>

namespace kao {
namespace {

struct FaceScene {
    FaceSurface face;
    std::vector<FacePart> part;
    std::unique_ptr<RayDevice> device;
    std::unique_ptr<RayScene> scene;
};

// The demo face with its own parameters, the upper lids at `upper_lid_deg` (0: both lids as the
// photos show them, closed) and the lips parted by `lips_deg`, diced for
// a frontal camera, with its eyeballs.
FaceScene demo_face(double lips_deg, double upper_lid_deg, double lower_lid_deg = -1) {
    const FaceDescription d = load_face_file(std::string(KAO_SOURCE_DIR) + "/scenes/faces/lee/face.json");
    FaceBuildInput in(reconstruct_points(d.photos, d.path).points);
    in.params = d.params;
    in.params.mouth.lips_part_deg = lips_deg;
    in.params.lids.upper_deg = upper_lid_deg;
    if (upper_lid_deg == 0) in.params.lids.lower_deg = 0;  // closed: both lids as photographed
    if (lower_lid_deg >= 0) in.params.lids.lower_deg = lower_lid_deg;
    FaceScene fs;
    fs.face = build_face_surface(in);
    FacePatches p = fs.face.patches();
    fs.part = p.part;
    const PatchNetwork net(std::move(p.patches));
    DicingCamera cam;
    cam.world_to_camera = look_at_matrix(Vec3d(0, 1.5, 40), Vec3d(0, 1.5, 0), 0).inverse();
    cam.focal_px = 40 * 1000 / 3.0;
    cam.width = cam.height = 1000;
    std::vector<RaySphere> spheres;
    for (const Eyeball& e : fs.face.eyes) spheres.push_back({to_float(e.center), float(e.radius), Vec3f(0, 0, 1), 0});
    fs.device = std::make_unique<RayDevice>();
    std::vector<uint32_t> slots(net.size());
    for (size_t k = 0; k < slots.size(); ++k) slots[k] = uint32_t(fs.part[k]);
    fs.scene = std::make_unique<RayScene>(*fs.device, dice(net, cam, DicingRate{1.0, 4.0, 256}), slots, spheres);
    return fs;
}

// What a ray straight back (-z) from in front of the face through (x, y) meets first, and where.
enum class Hit { Nothing, Skin, Cavity, Teeth, Eyeball };
Hit first_hit(const FaceScene& fs, double x, double y, double* z = nullptr) {
    const RayHit hit = fs.scene->intersect(Ray{Vec3f(float(x), float(y), 10.0f), Vec3f(0, 0, -1)});
    if (z) *z = 10.0 - hit.t;
    if (!hit.found()) return Hit::Nothing;
    if (hit.geometry == RayScene::kSphereGeometry) return Hit::Eyeball;
    switch (fs.part[fs.scene->mesh().triangle_patch[hit.element]]) {
        case FacePart::Skin: return Hit::Skin;
        case FacePart::Cavity: return Hit::Cavity;
        case FacePart::Teeth: return Hit::Teeth;
    }
    return Hit::Nothing;
}

// How tall the eyeball shows between the lids: rays on the vertical through the lid points.
double eyeball_visible_height(const FaceScene& fs, const Eyeball& e) {
    const Vec3d ps = fs.face.landmark_point("ps_" + e.side), pi = fs.face.landmark_point("pi_" + e.side);
    const double x = 0.5 * (ps.x + pi.x), step = e.radius / 200;
    int hits = 0;
    for (double y = e.center.y - e.radius; y <= e.center.y + e.radius; y += step) hits += first_hit(fs, x, y) == Hit::Eyeball;
    return hits * step;
}

TEST(FaceOpenings, AnOpenEyeShowsItsEyeball) {
    const FaceScene fs = demo_face(0, 30);
    for (const Eyeball& e : fs.face.eyes) {
        const Vec3d ps = fs.face.landmark_point("ps_" + e.side), pi = fs.face.landmark_point("pi_" + e.side);
        EXPECT_GT(ps.y - pi.y, 0.2 * e.radius) << e.side;  // the lids have parted
        EXPECT_EQ(first_hit(fs, 0.5 * (ps.x + pi.x), 0.5 * (ps.y + pi.y)), Hit::Eyeball) << e.side;
        EXPECT_GT(eyeball_visible_height(fs, e), 0.3 * e.radius) << e.side;
    }
}

TEST(FaceOpenings, ClosedLidsShowAtMostTheFissure) {
    // The photos' closed eyes: the lid margins lie where the photos put ps and pi (about 0.3% of
    // the face width apart, the dark fissure line of a closed eye).
    const FaceScene fs = demo_face(0, 0);
    for (const Eyeball& e : fs.face.eyes) EXPECT_LT(eyeball_visible_height(fs, e), 0.1 * e.radius) << e.side;
}

TEST(FaceOpenings, LidsClosedPastEachOtherHideTheEyeball) {
    // The library's blink on the demo face: its lids (30 and 4 degrees open) closed by 40 and 4,
    // the upper lid over the lower one.
    const FaceScene fs = demo_face(0, 30 - 40, 0);
    for (const Eyeball& e : fs.face.eyes) EXPECT_EQ(eyeball_visible_height(fs, e), 0.0) << e.side;
}

TEST(FaceOpenings, APartedMouthShowsTheCavityOrTeethNeverTheHeadsInside) {
    const FaceScene fs = demo_face(10, 30);
    const Vec3d chl = fs.face.fit("ch_l")->on_surface, chr = fs.face.fit("ch_r")->on_surface;
    const double width = (chl - chr).length();
    const Vec2d sto = face_layout().node.at("sto");
    const double u0 = face_layout().node.at("ch_r").x, u1 = face_layout().node.at("ch_l").x;
    int inside = 0, cavity = 0, teeth = 0;
    // Between the margins along the middle half of the seam: the lips themselves may be met (their
    // tucked margins), but nothing behind the lips except the cavity and the teeth.
    for (int i = 0; i <= 10; ++i) {
        const double u = u0 + (u1 - u0) * (0.25 + 0.05 * i);
        const Vec3d up = fs.face.evaluate(u, sto.y, false), down = fs.face.evaluate(u, sto.y, true);
        ASSERT_GT(up.y - down.y, 0.01 * width) << "the lips have parted at u " << u;
        for (int j = 1; j < 4; ++j) {
            double z = 0;
            const Hit h = first_hit(fs, 0.5 * (up.x + down.x), down.y + (up.y - down.y) * j / 4.0, &z);
            cavity += h == Hit::Cavity;
            teeth += h == Hit::Teeth;
            inside += h == Hit::Nothing || (h == Hit::Skin && z < std::min(up.z, down.z) - 0.1 * width);
        }
    }
    EXPECT_EQ(inside, 0);
    EXPECT_GT(cavity + teeth, 15);
}

}  // namespace
}  // namespace kao
