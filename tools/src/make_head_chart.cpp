// kao_make_head_chart (run as tools/make-head-chart): the chart of the head model on kao's face
// layout, scenes/head-model/kao-chart.json: each model vertex's (u, w), so that a fitted head can
// be turned into kao's control net (face/head_net). Made once from the model's generic neutral
// head alone (no face kao builds, no scan), so it is the same for every face [S5.2]:
//   1. the neutral head's landmarks (kao-landmarks.json) become feature points, every axis known;
//   2. kao builds that face with S3.1's analytic profiles, and every model vertex is projected to
//      the closest point of its skin (the shared spline, closed across the openings);
//   3. rounds of "fit the net to the vertices at their (u, w) (HeadNetFitter), build through the
//      landmarks (S3.2), project again" settle the chart;
//   4. the ears (kao's surface has none) are never charted: the model's vertices 6706-8167, the
//      block between its narrow face (0-6705) and the scalp (checked: every one at |x| > 6.38 cm
//      inside the ears' box, y -2.6..3.6, z -1.7..2.6); nor are vertices farther than --drop-cm
//      from the final surface, nor those more than --neck-margin-cm below the neck's base ring
//      (the plane through the four nk landmarks): the model's shoulders and its slanted cut flare
//      out there, and charting them bent the net's last rows into a shelf that folded under the
//      neck. Below the ring a face's net is a straight tube (face/neck_end);
//   5. nor are the narrow face's inner sheets, which kao's skin does not have: the lips' inner
//      faces curling into the mouth, the nostrils' walls, the lids' margins turning in toward the
//      eyeballs. Projected onto kao's skin they land back to front, over the outer skin's own
//      vertices, and a net fitted through both sheets at once comes out lumpy there: a notch by
//      each nose wing, a cleft and a pursed look in the lips (issue 27). A triangle of the narrow
//      face (vertices 0-6705) whose (u, w) image is turned over against its 3D one, seen from
//      outside, leaves its vertices out, repeated until none is left folded. The scalp's few
//      folded triangles, at the ears' roots, are skin and stay.
#include "base/error.h"
#include "base/exit_codes.h"
#include "face/face_surface.h"
#include "face/head_net.h"
#include "face/landmarks.h"
#include "face/neck_end.h"
#include "io/head_model_file.h"
#include <CLI/CLI.hpp>
#include <tbb/parallel_for.h>
#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <unordered_map>

namespace {

using namespace kao;

// Samples of a surface on a (u, w) grid in a voxel hash, for closest-point queries.
class SurfaceSamples {
public:
    SurfaceSamples(const SplineSurface& s, int nu, int nw, double cell) : s_(s), nu_(nu), nw_(nw), cell_(cell) {
        points_.resize(size_t(nu) * size_t(nw + 1));
        for (int j = 0; j <= nw; ++j)
            for (int i = 0; i < nu; ++i) {
                const Vec3d p = s.evaluate(double(i) / nu, double(j) / nw);
                points_[size_t(i) + size_t(nu) * size_t(j)] = p;
                grid_[key(p)].push_back(uint32_t(i + nu * j));
            }
    }
    // The closest sample within one cell's reach, refined by two local searches; false if none.
    bool closest(const Vec3d& q, Vec2d& uw, double& distance) const {
        double best = 1e300;
        int64_t found = -1;
        const int64_t cx = cell_of(q.x), cy = cell_of(q.y), cz = cell_of(q.z);
        for (int64_t dz = -1; dz <= 1; ++dz)
            for (int64_t dy = -1; dy <= 1; ++dy)
                for (int64_t dx = -1; dx <= 1; ++dx) {
                    const auto it = grid_.find(pack(cx + dx, cy + dy, cz + dz));
                    if (it == grid_.end()) continue;
                    for (uint32_t k : it->second) {
                        const double d = (points_[k] - q).length2();
                        if (d < best) best = d, found = k;
                    }
                }
        if (found < 0) return false;
        uw = Vec2d(double(found % nu_) / nu_, double(found / nu_) / nw_);
        double step_u = 1.0 / nu_, step_w = 1.0 / nw_;
        for (int round = 0; round < 3; ++round) {
            const Vec2d centre = uw;
            for (int b = -3; b <= 3; ++b)
                for (int a = -3; a <= 3; ++a) {
                    Vec2d t(centre.x + a * step_u / 3, std::clamp(centre.y + b * step_w / 3, 0.0, 1.0));
                    t.x -= std::floor(t.x);
                    const double d = (s_.evaluate(t.x, t.y) - q).length2();
                    if (d < best) best = d, uw = t;
                }
            step_u /= 3;
            step_w /= 3;
        }
        distance = std::sqrt(best);
        return true;
    }

private:
    int64_t cell_of(double x) const { return int64_t(std::floor(x / cell_)); }
    static int64_t pack(int64_t x, int64_t y, int64_t z) { return (x & 0xfffff) | ((y & 0xfffff) << 20) | ((z & 0xfffff) << 40); }
    int64_t key(const Vec3d& p) const { return pack(cell_of(p.x), cell_of(p.y), cell_of(p.z)); }
    const SplineSurface& s_;
    int nu_, nw_;
    double cell_;
    std::vector<Vec3d> points_;
    std::unordered_map<int64_t, std::vector<uint32_t>> grid_;
};

struct Chart {
    std::vector<Vec2d> uw;
    std::vector<char> charted;
    std::vector<double> distance;
};

constexpr int kEarsBegin = 6706, kEarsEnd = 8168;

// The twice-signed area of a triangle's (u, w) image, u unwrapped across the periodic seam. The
// model's triangles turn counter-clockwise seen from outside; u runs toward the subject's left and
// w down, so an unfolded chart turns each one clockwise: a negative area.
double chart_area(const std::vector<Vec2d>& uw, const std::array<int, 3>& t) {
    const Vec2d a = uw[size_t(t[0])];
    Vec2d b = uw[size_t(t[1])], c = uw[size_t(t[2])];
    b.x -= std::round(b.x - a.x);
    c.x -= std::round(c.x - a.x);
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Leaves the narrow face's inner sheets out of `c` (header, step 5); returns how many vertices.
int drop_inner_sheets(const HeadModel& m, Chart& c) {
    int dropped = 0;
    // Each pass leaves out every vertex of every triangle folded at its start, so a fold's whole
    // fan goes at once, not only its first triangle's corners.
    for (bool folded = true; folded;) {
        std::vector<int> out;
        for (const auto& t : m.triangles) {
            const bool face = t[0] < kEarsBegin && t[1] < kEarsBegin && t[2] < kEarsBegin;
            if (!face || !c.charted[size_t(t[0])] || !c.charted[size_t(t[1])] || !c.charted[size_t(t[2])]) continue;
            if (chart_area(c.uw, t) < 0) continue;
            out.insert(out.end(), t.begin(), t.end());
        }
        for (int k : out) dropped += c.charted[size_t(k)], c.charted[size_t(k)] = 0;
        folded = !out.empty();
    }
    return dropped;
}

Chart project(const SplineSurface& skin, const std::vector<Vec3d>& vertices, double reach, const std::vector<char>& chartable) {
    const SurfaceSamples samples(skin, 1200, 800, reach);
    Chart c{std::vector<Vec2d>(vertices.size()), std::vector<char>(vertices.size(), 0), std::vector<double>(vertices.size(), 1e300)};
    tbb::parallel_for(size_t(0), vertices.size(), [&](size_t v) {
        if (!chartable[v]) return;
        Vec2d uw;
        double d;
        if (samples.closest(vertices[v], uw, d) && d <= reach) {
            c.uw[v] = uw;
            c.distance[v] = d;
            c.charted[v] = uw.y < 0.995;  // the neck's open end is no place for a vertex
        }
    });
    return c;
}

int run(const std::string& dir, int rounds, double drop_cm, double bending, double neck_margin_cm) {
    const HeadModel m = load_head_model(dir, false);
    std::vector<Vec3d> vertices(size_t(m.vertex_count));
    for (int v = 0; v < m.vertex_count; ++v) vertices[size_t(v)] = m.vertex(m.neutral, v);
    const NeckRing neck = neck_ring(m.landmark(m.neutral, "nk_f"), m.landmark(m.neutral, "nk_b"),
                                    m.landmark(m.neutral, "nk_l"), m.landmark(m.neutral, "nk_r"));
    std::vector<char> chartable(vertices.size(), 1);
    for (int v = 0; v < m.vertex_count; ++v)
        chartable[size_t(v)] = !(v >= kEarsBegin && v < kEarsEnd) && neck.height(vertices[size_t(v)]) >= -neck_margin_cm;
    std::vector<FeaturePoint> points;
    for (const Landmark& l : landmark_table())
        points.push_back({l.name, m.landmark(m.neutral, l.name), kKnownAll, 0, false});
    FaceBuildInput in(points);
    FaceSurface face = build_face_surface(in);
    Chart chart = project(face.fine_photographed, vertices, 4.0, chartable);
    for (int r = 1; r <= rounds; ++r) {
        const HeadNetFitter fitter(chart.uw, chart.charted, bending);
        std::vector<Vec3d> targets;
        for (const std::string& name : fitter.landmarks()) targets.push_back(m.landmark(m.neutral, name));
        in.head = std::make_shared<const FaceHead>(FaceHead{fitter.fit(vertices, m.landmark(m.neutral, "v"), targets), {}});
        face = build_face_surface(in);
        chart = project(face.fine_photographed, vertices, r == rounds ? drop_cm : 4.0 / r, chartable);
        double sum = 0;
        int n = 0;
        for (size_t v = 0; v < vertices.size(); ++v)
            if (chart.charted[v]) sum += chart.distance[v], ++n;
        std::cout << "round " << r << ": " << n << " of " << vertices.size() << " vertices charted, mean distance "
                  << sum / std::max(n, 1) << " cm\n";
    }
    std::cout << drop_inner_sheets(m, chart) << " vertices of the face's inner sheets left out\n";
    write_head_chart(dir + "/kao-chart.json", chart.uw, chart.charted);
    std::cout << "wrote " << dir << "/kao-chart.json\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"make-head-chart: each head-model vertex's (u, w) on kao's face layout (kao-chart.json)"};
    std::string dir = kao::default_head_model_dir();
    int rounds = 4;
    double drop_cm = 0.5;
    double neck_margin_cm = 0.0;
    // The chart's rounds want the net close to the vertices (a light bending term), so that each
    // projection lands where the vertex is; a face's build bends more (HeadNetFitter's default).
    double bending = 0.001;
    app.add_option("--model", dir, "The head model's folder (default: scenes/head-model)");
    app.add_option("--rounds", rounds, "Rounds of fit and re-projection")->check(CLI::Range(1, 20));
    app.add_option("--bending", bending, "The bending weight of the rounds' net fits")->check(CLI::PositiveNumber);
    app.add_option("--drop-cm", drop_cm, "Vertices farther than this from the surface stay uncharted")->check(CLI::PositiveNumber);
    app.add_option("--neck-margin-cm", neck_margin_cm, "Vertices farther than this below the neck's base ring stay uncharted")
        ->check(CLI::NonNegativeNumber);
    CLI11_PARSE(app, argc, argv);
    return kao::run_with_exit_codes("make-head-chart", [&] { return run(dir, rounds, drop_cm, bending, neck_margin_cm); });
}
