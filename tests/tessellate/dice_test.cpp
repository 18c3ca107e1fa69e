// Adaptive dicing: accuracy at the dicing rate, agreement across shared borders, a closed
// manifold (no cracks, no T-junctions), and rays aimed exactly at shared borders never passing
// through the surface; a rendered frame's rate (DicingRate::for_frame): fewer segments where the
// surface is flat on screen, coarser where the camera does not see it, the same guarantees.
#include "render/ray_scene.h"
#include "support/patches.h"
#include "surface/spline_surface.h"
#include "tessellate/dice.h"
#include "tessellate/edge_factor.h"
#include "tessellate/normal_turn.h"
#include "tessellate/patch_visibility.h"
#include "scene/camera_path.h"
#include <gtest/gtest.h>
#include <map>
#include <random>
#include <set>

namespace kao {
namespace {

DicingCamera camera_at(const Vec3d& eye, int width = 640, int height = 360) {
    DicingCamera c;
    c.world_to_camera = look_at_matrix(eye, Vec3d(0, 0, 0), 0).inverse();
    c.focal_px = 35.0 / 36.0 * width;
    c.width = width;
    c.height = height;
    return c;
}

struct Diced {
    PatchNetwork net;
    DicingCamera cam;
    std::vector<PatchDicing> plan;
    TriangleMesh mesh;
};

Diced dice_ring_at(const DicingRate& rate, const Vec3d& eye = Vec3d(0.4, 1.6, 3.2)) {
    Diced d{PatchNetwork(test::ring_patches(8, 6)), camera_at(eye), {}, {}};
    d.plan = plan_dicing(d.net, d.cam, rate);
    d.mesh = dice(d.net, d.plan);
    return d;
}

Diced dice_ring(double rate_px, const Vec3d& eye = Vec3d(0.4, 1.6, 3.2)) {
    DicingRate rate;
    rate.pixels = rate_px;
    return dice_ring_at(rate, eye);
}

// Every undirected mesh edge is used by exactly two triangles, in opposite directions: no
// cracks, no T-junctions, consistent winding.
void expect_closed_manifold(const TriangleMesh& mesh, const std::string& what) {
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (size_t t = 0; t < mesh.triangle_count(); ++t)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = mesh.indices[3 * t + k], b = mesh.indices[3 * t + (k + 1) % 3];
            ASSERT_NE(a, b) << "degenerate triangle " << t << " " << what;
            ++directed[{a, b}];
        }
    for (const auto& [e, n] : directed) {
        ASSERT_EQ(n, 1) << "edge used twice in one direction " << what;
        ASSERT_EQ(directed.count({e.second, e.first}), 1u) << "open edge " << what;
    }
}

TEST(Dice, SharedBordersGetTheSameSegmentCountFromBothSides) {
    const Diced d = dice_ring(1.0);
    for (const Border& b : d.net.borders()) {
        ASSERT_TRUE(b.shared);
        EXPECT_EQ(d.plan[b.sides[0].patch].edge[int(b.sides[0].edge)],
                  d.plan[b.sides[1].patch].edge[int(b.sides[1].edge)]);
    }
}

TEST(Dice, TheFinerOfTwoCamerasPlansStaysCrackFreeAndFinerThanEither) {
    // The fast preview's one plan for a shot: count by count the finer of its frames' plans.
    const DicingRate rate = DicingRate::for_frame(2.0, 4.0);
    const Diced near = dice_ring_at(rate, Vec3d(0.1, 0.3, 1.6)), far = dice_ring_at(rate, Vec3d(3, 9, 20));
    std::vector<PatchDicing> both = far.plan;
    take_finer(both, near.plan);
    bool finer_than_far = false;
    for (size_t p = 0; p < both.size(); ++p) {
        for (int e = 0; e < 4; ++e) {
            EXPECT_EQ(both[p].edge[e], std::max(near.plan[p].edge[e], far.plan[p].edge[e]));
            finer_than_far = finer_than_far || both[p].edge[e] > far.plan[p].edge[e];
        }
        EXPECT_EQ(both[p].nu, std::max(near.plan[p].nu, far.plan[p].nu));
        EXPECT_EQ(both[p].nw, std::max(near.plan[p].nw, far.plan[p].nw));
    }
    EXPECT_TRUE(finer_than_far) << "the near camera asks for more somewhere";
    expect_closed_manifold(dice(near.net, both), "the finer of two plans");
    std::vector<PatchDicing> other_network(3);
    EXPECT_THROW(take_finer(both, other_network), std::invalid_argument);
}

TEST(Dice, ClosedNetworkGivesAClosedManifold) {
    for (double rate : {1.0, 3.0, 17.0}) expect_closed_manifold(dice_ring(rate).mesh, "at rate " + std::to_string(rate));
    // A frame's rate: the flatness rule and hidden patches coarser, from near, far and inside.
    for (const Vec3d& eye : {Vec3d(0.4, 1.6, 3.2), Vec3d(0.1, 0.3, 1.6), Vec3d(3, 9, 20), Vec3d(0, 0, 0)})
        expect_closed_manifold(dice_ring_at(DicingRate::for_frame(1.0, 4.0), eye).mesh, "with a frame's rate");
}

// A dome: a periodic-by-open spline surface whose first control row is one point (a pole, like the
// crown of a head) and whose last border is open (like the neck).
PatchNetwork dome() {
    const QuarticSpline u({0, 1, 2, 3, 4, 5, 6, 7, 8}, true), w({0, 1, 2, 3, 4}, false);
    SplineSurface s(u, w);
    for (int j = 0; j < s.nw(); ++j)
        for (int i = 0; i < s.nu(); ++i) {
            const double a = 2 * kPi * u.greville(i) / 8, r = j == 0 ? 0.0 : 0.3 + 0.1 * j;
            s.control(i, j) = Vec3d(r * std::cos(a), 1.0 - 0.25 * j, r * std::sin(a));
        }
    return PatchNetwork(s.patches());
}

TEST(Dice, APoleBecomesOneVertexAndTheMeshStaysManifold) {
    const PatchNetwork net = dome();
    int collapsed = 0, open = 0;
    for (const Border& b : net.borders()) {
        collapsed += b.collapsed;
        open += !b.shared && !b.collapsed;
    }
    EXPECT_EQ(collapsed, 8);  // the crown: one collapsed border per patch of the first row
    EXPECT_EQ(open, 8);       // the neck
    const TriangleMesh m = dice(net, camera_at(Vec3d(0.5, 2.5, 3.0)), DicingRate{2.0, 4.0, 256});
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (size_t t = 0; t < m.triangle_count(); ++t)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = m.indices[3 * t + k], b = m.indices[3 * t + (k + 1) % 3];
            ASSERT_NE(a, b) << "degenerate triangle " << t;
            ++directed[{a, b}];
        }
    size_t boundary = 0;
    std::set<uint32_t> pole_neighbours;
    for (const auto& [e, n] : directed) {
        ASSERT_EQ(n, 1);
        if (!directed.count({e.second, e.first})) ++boundary;
        if (m.positions[e.first].y > 0.999999f) pole_neighbours.insert(e.first);
    }
    EXPECT_EQ(pole_neighbours.size(), 1u);  // exactly one vertex at the crown
    EXPECT_GT(boundary, 8u);                // only the neck is open
    for (const auto& [e, n] : directed)
        if (!directed.count({e.second, e.first})) {
            EXPECT_LT(m.positions[e.first].y, 0.0f) << "an open edge away from the neck";
        }
}

// The largest on-screen distance between a triangle's point and the surface at the same (u, w)
// (what the shading and the texture see), and the largest angle between the interpolated
// corner normals and the surface's normal there, over the on-screen triangles of the patches
// that `counts` says (all when it is empty).
struct SurfaceError {
    double pixels = 0, normal_radians = 0;
};
SurfaceError surface_error(const Diced& d, const std::vector<bool>& counts = {}) {
    const TriangleMesh& m = d.mesh;
    SurfaceError worst;
    const double bary[7][3] = {{1 / 3.0, 1 / 3.0, 1 / 3.0}, {0.5, 0.5, 0}, {0, 0.5, 0.5}, {0.5, 0, 0.5},
                               {0.25, 0.25, 0.5},         {0.5, 0.25, 0.25}, {0.25, 0.5, 0.25}};
    for (size_t t = 0; t < m.triangle_count(); ++t) {
        if (!counts.empty() && !counts[m.triangle_patch[t]]) continue;
        const BiquarticPatch& patch = d.net.patch(m.triangle_patch[t]);
        for (const auto& b : bary) {
            Vec3d flat(0.0), n(0.0);
            Vec2d uw(0.0);
            for (int k = 0; k < 3; ++k) {
                flat += Vec3d(m.positions[m.indices[3 * t + k]]) * b[k];
                n += Vec3d(m.normals[m.indices[3 * t + k]]) * b[k];
                uw += Vec2d(m.corner_uw[3 * t + k]) * b[k];
            }
            Vec2d r0, r1;
            double z0, z1;
            if (!d.cam.project(flat, r0, z0) || !d.cam.project(patch.evaluate(uw.x, uw.y), r1, z1)) continue;
            if (r1.x < 0 || r1.y < 0 || r1.x > d.cam.width || r1.y > d.cam.height) continue;
            worst.pixels = std::max(worst.pixels, (r0 - r1).length());
            const Vec3d truth = patch.normal(uw.x, uw.y);
            worst.normal_radians = std::max(worst.normal_radians, std::atan2(n.cross(truth).length(), n.dot(truth)));
        }
    }
    return worst;
}

TEST(Dice, TrianglesStayWithinHalfAPixelOfTheSurface) {
    const SurfaceError e = surface_error(dice_ring(1.0));
    EXPECT_LT(e.pixels, 0.5);
    EXPECT_GT(e.pixels, 0.0);
}

// The patches that a frame's rate dices at its own rate (not hidden).
std::vector<bool> seen_patches(const Diced& d) {
    const std::vector<uint8_t> hidden = hidden_patches(d.net, d.cam);
    std::vector<bool> seen(d.net.size());
    for (uint32_t p = 0; p < d.net.size(); ++p) seen[p] = !hidden[p];
    return seen;
}

TEST(Dice, TheFlatnessRuleDicesFewerTrianglesWithinAQuarterOfAPixel) {
    for (const Vec3d& eye : {Vec3d(0.4, 1.6, 3.2), Vec3d(0.1, 0.5, 1.4)}) {
        const Diced fine = dice_ring(1.0, eye), flat = dice_ring_at(DicingRate::for_frame(1.0, 4.0), eye);
        EXPECT_LT(flat.mesh.triangle_count() * 4, fine.mesh.triangle_count()) << "fewer than a quarter";
        // Where the camera sees the ring: the chords within the flatness tolerance (0.25 px), and
        // the shading normal within a degree of the surface's.
        const SurfaceError e = surface_error(flat, seen_patches(flat));
        EXPECT_LT(e.pixels, 0.25);
        EXPECT_GT(e.pixels, 0.02) << "the rule lets the chords stray further than 1-pixel edges do";
        EXPECT_LT(e.normal_radians, 0.0175);
        // Hidden patches: at offscreen_scale (4) times the tolerance.
        std::vector<bool> hidden = seen_patches(flat);
        hidden.flip();
        EXPECT_LT(surface_error(flat, hidden).pixels, 1.0);
    }
}

TEST(Dice, AFlatPatchGetsTheSmallestGridAndATwistingOneSegmentsForItsNormal) {
    // A square 2 units wide 4 units in front of the camera: some 300 pixels wide on screen.
    const DicingCamera cam = camera_at(Vec3d(0, 0, 4));
    BiquarticPatch flat, twisted;
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) {
            const double x = -1 + 0.5 * i, y = -1 + 0.5 * j;
            flat.cp(i, j) = Vec3d(x, y, 0);
            twisted.cp(i, j) = Vec3d(x, y, 0.5 * x * y);  // a saddle: straight borders, a turning normal
        }
    const DicingRate rate = DicingRate::for_frame(1.0, 4.0);
    const PatchDicing f = plan_dicing(PatchNetwork({flat}), cam, rate)[0];
    EXPECT_EQ(f.nu, 2);
    EXPECT_EQ(f.nw, 2);
    for (int e = 0; e < 4; ++e) EXPECT_EQ(f.edge[e], 1);
    EXPECT_GT(plan_dicing(PatchNetwork({flat}), cam, DicingRate{})[0].edge[0], 200) << "the length rule alone";
    // The saddle's borders are straight lines, but the normal turns along them by about 48 degrees
    // (from (0.5, 0.5, 1) to (0.5, -0.5, 1)): the turn rule asks for 0.2 radians per segment.
    const PatchDicing t = plan_dicing(PatchNetwork({twisted}), cam, rate)[0];
    const NormalTurn turn = normal_turn(twisted);
    for (int e = 0; e < 4; ++e) {
        EXPECT_NEAR(turn.edge[e], std::acos(2.0 / 3.0), 1e-3);
        EXPECT_EQ(t.edge[e], int(std::ceil(turn.edge[e] / 0.2)));
    }
    EXPECT_GE(t.nu, 5);
    EXPECT_GE(t.nw, 5);
}

TEST(Dice, PatchesBehindOthersOrOutsideTheFrameAreHidden) {
    const DicingCamera cam = camera_at(Vec3d(0, 0, 4));
    // A dome in front, another dome the same size right behind it, one far right of the frame,
    // one behind the camera, and one facing away with nothing in front of it.
    auto dome = [](const Vec3d& at, double side, bool flip) {
        BiquarticPatch p;
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 5; ++i) {
                const double a = side * (-0.5 + 0.25 * i), b = side * (-0.5 + 0.25 * j);
                p.cp(i, j) = at + (flip ? Vec3d(b, a, 0) : Vec3d(a, b, 0)) - Vec3d(0, 0, 0.3 * (a * a + b * b));
            }
        return p;
    };
    const PatchNetwork net({dome(Vec3d(0, 0, 0), 1.0, false), dome(Vec3d(0, 0, -1), 0.9, false),
                            dome(Vec3d(12, 0, 0), 1.0, false), dome(Vec3d(0, 0, 8), 1.0, false),
                            dome(Vec3d(-1.2, 0, 0), 1.0, true)});
    const std::vector<uint8_t> hidden = hidden_patches(net, cam);
    EXPECT_EQ(hidden, (std::vector<uint8_t>{0, 1, 1, 1, 0}));
    // Peeking out by about 4 pixels (a buffer cell) past the front dome's outline, the one behind
    // is seen.
    const PatchNetwork peeking({dome(Vec3d(0, 0, 0), 1.0, false), dome(Vec3d(0.2, 0, -1), 0.9, false)});
    EXPECT_EQ(hidden_patches(peeking, cam), (std::vector<uint8_t>{0, 0}));
    // A hidden patch is diced coarser than the same patch seen (the length rule: 4 times the
    // edge length, a sixteenth of the grid).
    DicingRate rate;
    rate.coarser_hidden = true;
    const std::vector<PatchDicing> plan = plan_dicing(net, cam, rate);
    const std::vector<PatchDicing> seen = plan_dicing(PatchNetwork({net.patch(1)}), cam, rate);
    EXPECT_GT(seen[0].edge[0], 100);
    EXPECT_NEAR(plan[1].edge[0], seen[0].edge[0] / 4.0, 1.0);
    EXPECT_LT(plan[1].nu * plan[1].nw * 10, seen[0].nu * seen[0].nw);
}

TEST(Dice, TheCameraNeverSeesAHiddenPatch) {
    // Rays through every pixel of the frame, against the ring diced at the length rule alone:
    // none may land on a patch the frame's rate dices as hidden, from near and far.
    for (const Vec3d& eye : {Vec3d(0.4, 1.6, 3.2), Vec3d(2.5, 0.2, 0.4), Vec3d(0.1, 0.5, 1.4)}) {
        const Diced d = dice_ring(2.0, eye);
        const std::vector<bool> seen = seen_patches(d);
        EXPECT_LT(std::count(seen.begin(), seen.end(), true), int(seen.size())) << "some patches are hidden";
        RayDevice device;
        const RayScene scene(device, d.mesh, std::vector<uint32_t>(d.net.size(), 0));
        const Mat4d to_world = d.cam.world_to_camera.inverse();
        int hits = 0;
        for (int y = 0; y < d.cam.height; ++y)
            for (int x = 0; x < d.cam.width; ++x) {
                const Vec3d dir_cam((x + 0.5 - 0.5 * d.cam.width) / d.cam.focal_px,
                                    -(y + 0.5 - 0.5 * d.cam.height) / d.cam.focal_px, -1.0);
                const Vec3d dir = transform_direction(to_world, dir_cam).normalized();
                const RayHit hit = scene.intersect(Ray{Vec3f(d.cam.eye()), Vec3f(dir)});
                if (!hit.found()) continue;
                ++hits;
                ASSERT_TRUE(seen[d.mesh.triangle_patch[hit.element]]) << "pixel " << x << ", " << y;
            }
        EXPECT_GT(hits, 1000);
    }
}

TEST(Dice, EveryVertexKnowsWhereOnWhichPatchItWasEvaluated) {
    const Diced d = dice_ring(2.0);
    const TriangleMesh& m = d.mesh;
    ASSERT_EQ(m.vertex_patch.size(), m.positions.size());
    for (size_t v = 0; v < m.positions.size(); ++v) {
        const Vec2f uw = m.vertex_uw[v];
        const Vec3d p = d.net.patch(m.vertex_patch[v]).evaluate(uw.x, uw.y);
        ASSERT_LT((Vec3d(m.positions[v]) - p).length(), 1e-6) << "vertex " << v;
    }
    // A triangle's corner (u, w) on its own patch lands on the same vertex position, also where
    // the vertex was evaluated on the neighbouring patch (a shared border).
    for (size_t t = 0; t < m.triangle_count(); ++t)
        for (int k = 0; k < 3; ++k) {
            const Vec2f uw = m.corner_uw[3 * t + k];
            const Vec3d p = d.net.patch(m.triangle_patch[t]).evaluate(uw.x, uw.y);
            ASSERT_LT((Vec3d(m.positions[m.indices[3 * t + k]]) - p).length(), 1e-6) << "triangle " << t;
        }
}

TEST(Dice, EdgeLengthsFollowTheDicingRate) {
    const Diced fine = dice_ring(1.0), coarse = dice_ring(4.0);
    // Four times the edge length is about a sixteenth of the triangles.
    const double ratio = double(fine.mesh.triangle_count()) / double(coarse.mesh.triangle_count());
    EXPECT_GT(ratio, 8.0);
    EXPECT_LT(ratio, 20.0);
    // Border segments on screen average no more than the rate (the count is rounded up); the
    // parameter spacing is uniform, so single segments vary with the curve's speed on screen.
    for (const Border& b : fine.net.borders()) {
        double sum = 0, longest = 0;
        int counted = 0;
        const auto curve = fine.net.patch(b.sides[0].patch).edge_curve(b.sides[0].edge);
        const int n = fine.plan[b.sides[0].patch].edge[int(b.sides[0].edge)];
        for (int k = 0; k < n; ++k) {
            Vec2d r0, r1;
            double z;
            if (!fine.cam.project(evaluate_quartic(curve, double(k) / n), r0, z) ||
                !fine.cam.project(evaluate_quartic(curve, double(k + 1) / n), r1, z))
                continue;
            sum += (r1 - r0).length();
            longest = std::max(longest, (r1 - r0).length());
            ++counted;
        }
        if (counted == n) {
            EXPECT_LE(sum / n, 1.05);
            EXPECT_LT(longest, 3.0);
        }
    }
}

TEST(Dice, OffScreenAndBehindTheCameraIsCoarser) {
    DicingCamera cam = camera_at(Vec3d(0, 0, 5));
    const std::array<Vec3d, 5> in_front = {Vec3d(-1, 0, 0), Vec3d(-0.5, 0, 0), Vec3d(0, 0, 0), Vec3d(0.5, 0, 0), Vec3d(1, 0, 0)};
    std::array<Vec3d, 5> behind = in_front, beside = in_front;
    for (auto& p : behind) p.z = 10;   // 5 units behind the camera
    for (auto& p : beside) p.x += 40;  // far outside the frame at the same depth
    DicingRate rate;
    const int f = edge_factor(in_front, cam, rate);
    EXPECT_GT(f, 50);
    EXPECT_LT(edge_factor(behind, cam, rate), f / 2);
    // Off-screen: the rate is multiplied by offscreen_scale (4).
    EXPECT_NEAR(edge_factor(beside, cam, rate), f / 4.0, 2.0);
}

// The exact (double precision) first hit of a ray against the mesh near distance `dist`: returns
// the largest barycentric coordinate of the triangle that contains it (1 at a vertex), or -1 if
// no triangle does: a true hole.
double exact_hit_near(const TriangleMesh& mesh, const Vec3d& o, const Vec3d& d, double dist) {
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        const Vec3d a(mesh.positions[mesh.indices[3 * t]]), b(mesh.positions[mesh.indices[3 * t + 1]]),
            c(mesh.positions[mesh.indices[3 * t + 2]]);
        const Vec3d e1 = b - a, e2 = c - a, pv = d.cross(e2), tv = o - a, qv = tv.cross(e1);
        const double det = e1.dot(pv);
        if (det == 0) continue;
        const double u = tv.dot(pv) / det, v = d.dot(qv) / det, tt = e2.dot(qv) / det;
        if (u >= 0 && v >= 0 && u + v <= 1 && std::abs(tt - dist) < 1e-3) return std::max({u, v, 1 - u - v});
    }
    return -1;
}

void expect_no_ray_through_a_border(const Diced& d, const Vec3d& eye, int min_rays) {
    const TriangleMesh& mesh = d.mesh;
    RayDevice device;
    const RayScene scene(device, mesh, std::vector<uint32_t>(d.net.size(), 0));
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int rays = 0, failures = 0, grazing = 0, embree_vertex_misses = 0;
    auto shoot = [&](const Vec3d& target, const Vec3d& normal) {
        const Vec3d dir = (target - eye).normalized();
        const double dist = (target - eye).length();
        const RayHit hit = scene.intersect(Ray{Vec3f(eye), Vec3f(dir)});
        ++rays;
        // The ring is closed: a ray toward a surface point crosses the surface at or before it.
        // Through a crack it would hit the inner side of the far wall instead (t > dist), or
        // nothing. Only near the silhouette (the ray within 3 degrees of the tangent plane) may a
        // ray aimed at the outline graze past it by the float rounding of its direction.
        const bool silhouette = std::abs(normal.dot(dir)) < 0.05;
        const bool passed = !hit.found() || hit.t > dist + 1e-3;
        if (passed && silhouette) ++grazing;
        else if (passed) {
            // Embree's robust mode still has tiny cracks exactly at vertices (RenderKit/embree
            // #174, #181): decide with an exact test of the same float ray against the mesh.
            const Vec3d o(hit.ray.origin), dd(hit.ray.direction);
            const double vertex_closeness = exact_hit_near(mesh, o, dd, dist);
            if (vertex_closeness > 1.0 - 1e-4) ++embree_vertex_misses;
            else ++failures;
        }
    };
    // Every mesh edge that lies on a patch border (both ends on the same border line): aim at
    // its vertices, its midpoint and random points along it, in the mesh's own float positions.
    auto on_border = [](const Vec2f& a, const Vec2f& b) {
        return (a.x == b.x && (a.x == 0.0f || a.x == 1.0f)) || (a.y == b.y && (a.y == 0.0f || a.y == 1.0f));
    };
    std::set<std::pair<uint32_t, uint32_t>> seen;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = mesh.indices[3 * t + k], b = mesh.indices[3 * t + (k + 1) % 3];
            const Vec2f ua = mesh.corner_uw[3 * t + k], ub = mesh.corner_uw[3 * t + (k + 1) % 3];
            if (!on_border(ua, ub) || !seen.insert({std::min(a, b), std::max(a, b)}).second) continue;
            const Vec3d pa(mesh.positions[a]), pb(mesh.positions[b]);
            const Vec3d normal = d.net.patch(mesh.triangle_patch[t]).normal(ua.x, ua.y);
            shoot(pa, normal);
            shoot((pa + pb) * 0.5, normal);
            for (int r = 0; r < 6; ++r) {
                const double s = unit(rng);
                shoot(pa * (1 - s) + pb * s, normal);
            }
        }
    }
    EXPECT_GT(rays, min_rays);
    EXPECT_EQ(failures, 0) << "of " << rays << " rays";
    EXPECT_LT(grazing, rays / 200) << "silhouette grazes";
    EXPECT_LT(embree_vertex_misses, rays / 200) << "Embree misses at exact vertex hits";
}

TEST(Dice, RaysAimedAtSharedBordersNeverPassThrough) {
    const Vec3d eye(0.4, 1.6, 3.2);
    expect_no_ray_through_a_border(dice_ring(1.0, eye), eye, 20000);
}

TEST(Dice, RaysAimedAtSharedBordersNeverPassThroughAFramesCoarserMesh) {
    // Seen patches beside hidden ones, flat ones beside curved ones: the borders' counts are
    // still made once per border, so the coarser mesh is as closed.
    const Vec3d eye(0.4, 1.6, 3.2);
    expect_no_ray_through_a_border(dice_ring_at(DicingRate::for_frame(1.0, 4.0), eye), eye, 2000);
}

}  // namespace
}  // namespace kao
