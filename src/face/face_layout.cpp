// FaceLayout's chart: each landmark's angle around the head and its height along the surface, as
// typical proportions put them; the knot grids follow from it.
#include "face/face_layout.h"
#include "face/landmarks.h"
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kao {

namespace {

struct Chart {
    const char* name;  // medial, or the left one of a pair (the right is mirrored: u -> 1 - u)
    double angle_deg;  // around the head from the front midline toward the subject's left
    double w;          // 0 at the crown, 1 at the neck's end
};

// clang-format off
const Chart kChart[] = {
    {"v", 0, 0.0},     {"tr", 0, 0.15},   {"g", 0, 0.27},    {"n", 0, 0.31},   {"se", 0, 0.34},
    {"prn", 0, 0.45},  {"c", 0, 0.475},   {"sn", 0, 0.495},  {"ls", 0, 0.525}, {"sto", 0, 0.55},
    {"li", 0, 0.575},  {"sl", 0, 0.60},   {"pg", 0, 0.635},  {"gn", 0, 0.665}, {"me", 0, 0.695},
    {"op", 180, 0.31}, {"nk_f", 0, 0.93}, {"nk_b", 180, 0.93},
    {"eu_l", 105, 0.21},   {"ft_l", 33, 0.22},   {"zy_l", 75, 0.41},  {"go_l", 88, 0.62},
    {"t_l", 90, 0.40},    {"ex_l", 33, 0.35},   {"en_l", 12, 0.35},   {"ps_l", 21, 0.35},
    {"pi_l", 21, 0.35},  {"or_l", 29, 0.40},   {"sci_l", 21, 0.27}, {"al_l", 10, 0.475},
    {"sbal_l", 6, 0.495}, {"cph_l", 2.5, 0.525}, {"ch_l", 13, 0.55}, {"nk_l", 135, 0.93},
};
// clang-format on

constexpr double kMerge = 1e-3;  // breaks closer than this are one knot

// Sorted unique breaks in [lo, hi]: the landmark values and a free break between each
// neighbouring pair (wrapping round when periodic).
std::vector<double> landmark_breaks(std::vector<double> values, double lo, double hi, bool periodic) {
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end(), [](double a, double b) { return std::abs(a - b) < kMerge; }),
                 values.end());
    std::vector<double> out;
    for (size_t i = 0; i < values.size(); ++i) {
        out.push_back(values[i]);
        if (i + 1 < values.size()) out.push_back(0.5 * (values[i] + values[i + 1]));
        else if (periodic) out.push_back(0.5 * (values[i] + values.front() + (hi - lo)));
    }
    for (double& v : out) v = v >= hi - kMerge && periodic ? v - (hi - lo) : v;
    out.push_back(lo);
    out.push_back(hi);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end(), [](double a, double b) { return std::abs(a - b) < kMerge; }), out.end());
    out.front() = lo;
    out.back() = hi;
    return out;
}

// Puts `level`'s breaks into `fine`: a break within kMerge of a fine one takes its value (so the
// level stays a subset of the fine grid), others are inserted.
void merge_level(std::vector<double>& level, std::vector<double>& fine) {
    for (double& c : level) {
        auto nearest = std::min_element(fine.begin(), fine.end(), [&](double a, double b) { return std::abs(a - c) < std::abs(b - c); });
        if (std::abs(*nearest - c) < kMerge) c = *nearest;
        else fine.insert(std::upper_bound(fine.begin(), fine.end(), c), c);
    }
}

std::vector<double> halved(const std::vector<double>& b) {
    std::vector<double> out;
    for (size_t i = 0; i + 1 < b.size(); ++i) {
        out.push_back(b[i]);
        out.push_back(0.5 * (b[i] + b[i + 1]));
    }
    out.push_back(b.back());
    return out;
}

}  // namespace

namespace {

FaceLayout make_layout() {
    FaceLayout l;
    std::vector<double> us, ws;
    for (const Chart& c : kChart) {
        const double u = 0.5 + c.angle_deg / 360.0;
        const std::string name = c.name;
        l.node[name] = Vec2d(u, c.w);
        const std::string mirror = mirror_landmark(name);
        if (mirror != name) l.node[mirror] = Vec2d(1.0 - u, c.w);
    }
    for (const auto& [name, uw] : l.node) {
        if (name == "v") continue;  // the pole: all of the first control row
        us.push_back(uw.x < 1.0 ? uw.x : 0.0);
        ws.push_back(uw.y);
    }
    for (const Landmark& lm : landmark_table())
        if (!l.node.count(lm.name)) throw std::logic_error("face layout: no place for landmark " + lm.name);
    for (int k = 0; k < 8; ++k) l.coarse_u.push_back(k / 8.0);
    l.coarse_u.push_back(1.0);
    l.coarse_w = {0.0, 0.12, 0.27, 0.40, 0.55, 0.695, 0.85, 1.0};
    l.fine_u = landmark_breaks(us, 0.0, 1.0, true);
    l.fine_w = landmark_breaks(ws, 0.0, 1.0, false);
    merge_level(l.coarse_u, l.fine_u);
    merge_level(l.coarse_w, l.fine_w);
    // Each level halves the one above; snapped into the fine grid before the next is made, so
    // every level contains the one above it and is contained in the fine grid.
    for (int k = 0; k < 2; ++k) {
        l.level_u.push_back(halved(k == 0 ? l.coarse_u : l.level_u.back()));
        l.level_w.push_back(halved(k == 0 ? l.coarse_w : l.level_w.back()));
        merge_level(l.level_u.back(), l.fine_u);
        merge_level(l.level_w.back(), l.fine_w);
    }
    // Snap the landmark nodes to the knots they were merged into.
    for (auto& [name, uw] : l.node) {
        for (double k : l.fine_u) if (std::abs(k - uw.x) < kMerge) uw.x = k;
        for (double k : l.fine_w) if (std::abs(k - uw.y) < kMerge) uw.y = k;
    }
    return l;
}

}  // namespace

const FaceLayout& face_layout() {
    static const FaceLayout layout = make_layout();
    return layout;
}

SplineSurface fine_grid() {
    const FaceLayout& l = face_layout();
    return SplineSurface(QuarticSpline(l.fine_u, true), QuarticSpline(l.fine_w, false));
}

}  // namespace kao
