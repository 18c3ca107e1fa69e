// A finished neck [issue 27, item 5]: seen from below the chin, the built head shows the outside
// of its skin. Cameras on a ring below the neck look up at the head (its skin and its eyeballs);
// the rays that meet the skin must meet it from outside (its outward normal turned toward the
// camera). The neck used to end in an open tube: from below, half the rays went in and met the
// inside of the head. Posed, the neck's end stays one point, so an expression cannot open it.
#include "expression/expression.h"
#include "face/neck_end.h"
#include "io/expression_file.h"
#include "io/face_from_file.h"
#include "render/ray_scene.h"
#include "scene/camera_path.h"
#include "tessellate/dice.h"
#include <gtest/gtest.h>
#include <cmath>
#include <string>

namespace kao {
namespace {

struct Seen {
    int outside = 0, inside = 0;
};

// Rays from eight cameras `below_deg` under the neck ring's plane, four face widths from the
// ring's centre, each a 48 x 48 fan over the head: how many meet the skin from outside, and how
// many clearly from inside.
Seen seen_from_below(const FaceSurface& face, double below_deg) {
    const Vec3d front = face.landmark_point("nk_f"), back = face.landmark_point("nk_b");
    const Vec3d left = face.landmark_point("nk_l"), right = face.landmark_point("nk_r");
    const Vec3d centre = (front + back + left + right) * 0.25;
    const PatchNetwork network(face.skin_patches());
    DicingCamera dicing;  // the length rule, seen from in front of the face
    dicing.world_to_camera = look_at_matrix(centre + Vec3d(0, 0, 4 * face.face_width), centre, 0).inverse();
    dicing.focal_px = 35.0 / 36.0 * dicing.width;
    const TriangleMesh mesh = dice(network, dicing, DicingRate{});
    std::vector<RaySphere> eyeballs;
    for (const Eyeball& e : face.eyes) eyeballs.push_back({to_float(e.center), float(e.radius), to_float(e.forward), 0});
    const RayDevice device;
    const RayScene scene(device, mesh, std::vector<uint32_t>(network.size(), 0), eyeballs);

    const Vec3d up = neck_ring(front, back, left, right).normal;
    const Vec3d side = up.cross(Vec3d(0, 0, 1)).normalized(), ahead_of_face = side.cross(up);
    const double reach = 4 * face.face_width, below = radians(below_deg);
    Seen seen;
    for (int c = 0; c < 8; ++c) {
        const double around = 2 * kPi * c / 8;
        const Vec3d out = side * std::cos(around) + ahead_of_face * std::sin(around);
        const Vec3d eye = centre + (out * std::cos(below) - up * std::sin(below)) * reach;
        const Vec3d ahead = (centre + up * (0.5 * face.face_width) - eye).normalized();
        const Vec3d right_of_view = ahead.cross(up).normalized(), top = right_of_view.cross(ahead);
        for (int y = 0; y < 48; ++y)
            for (int x = 0; x < 48; ++x) {
                const double sx = (x + 0.5) / 24 - 1, sy = (y + 0.5) / 24 - 1;
                const Vec3d d = (ahead + right_of_view * (0.5 * sx) + top * (0.5 * sy)).normalized();
                const RayHit hit = scene.intersect(Ray{to_float(eye), to_float(d)});
                if (!hit.found() || hit.geometry != RayScene::kMeshGeometry) continue;
                const uint32_t* t = &mesh.indices[3 * size_t(hit.element)];
                const Vec3f n = mesh.normals[t[0]] * (1 - hit.b1 - hit.b2) + mesh.normals[t[1]] * hit.b1 +
                                mesh.normals[t[2]] * hit.b2;
                // The skin's normal Pu x Pw points into the head (u runs to the subject's left, w
                // down), so a ray meets the outside where it runs along that normal. Grazing hits
                // at the outline may lean either way; only a clear inside counts.
                const double facing = double(n.normalized().dot(to_float(d)));
                if (facing < -0.2) ++seen.inside;
                else if (facing > 0) ++seen.outside;
            }
    }
    return seen;
}

TEST(ClosedNeck, FromBelowTheChinEveryHeadShowsTheOutsideOfItsSkin) {
    const std::string dir = std::string(KAO_SOURCE_DIR) + "/scenes/faces/";
    for (const std::string face : {"lee", "test-heads/broad", "test-heads/model-a"}) {
        DecodedPhotos photos;
        const std::shared_ptr<const MadeFace> made = face_from_file(dir + face + "/face.json", photos);
        for (double below : {45.0, 70.0}) {
            const Seen seen = seen_from_below(*made->neutral, below);
            EXPECT_GT(seen.outside, 1000) << face << " from " << below << " degrees below: the head is in view";
            // Not yet none: a few rays (0 to 5 of 1300 to 1800 when this was written) meet small
            // folds low on the neck's sides, the crease issue 27 still lists. The open tube showed
            // its inside to 440 to 700 rays, against 620 to 1370 that saw the outside.
            EXPECT_LE(seen.inside, seen.outside / 200) << face << " from " << below << " degrees below";
        }
    }
}

TEST(ClosedNeck, EveryExpressionOfTheLibraryKeepsTheNecksEndClosed) {
    DecodedPhotos photos;
    const std::string dir = std::string(KAO_SOURCE_DIR) + "/scenes/";
    const std::shared_ptr<const MadeFace> made = face_from_file(dir + "faces/lee/face.json", photos);
    const std::map<std::string, Expression> library = load_expression_folder(dir + "expressions/arkit");
    ASSERT_GT(library.size(), 50u);
    for (int i = 1; i < made->neutral->fine.nu(); ++i)
        ASSERT_EQ(made->neutral->fine.control(i, made->neutral->fine.nw() - 1), made->neutral->fine.control(0, made->neutral->fine.nw() - 1)) << "neutral";
    std::vector<WeightedExpression> all;
    for (const auto& [name, e] : library) {
        all.push_back({&e, 1.0});
        const FaceSurface posed = build_face_surface(posed_input(made->input, *made->neutral, {{&e, 1.0}}));
        const SplineSurface& s = posed.fine;
        for (int i = 1; i < s.nu(); ++i)
            ASSERT_EQ(s.control(i, s.nw() - 1), s.control(0, s.nw() - 1)) << name << ": column " << i << " of the last row";
    }
    const FaceSurface posed = build_face_surface(posed_input(made->input, *made->neutral, all));
    const SplineSurface& s = posed.fine;
    for (int i = 1; i < s.nu(); ++i) ASSERT_EQ(s.control(i, s.nw() - 1), s.control(0, s.nw() - 1)) << "all at once";
}

}  // namespace
}  // namespace kao
