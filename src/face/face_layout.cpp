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
    {"eu_l", 90, 0.21},   {"ft_l", 33, 0.22},   {"zy_l", 58, 0.41},  {"go_l", 68, 0.62},
    {"t_l", 84, 0.40},    {"ex_l", 26, 0.35},   {"en_l", 9, 0.35},   {"ps_l", 17, 0.33},
    {"pi_l", 17, 0.375},  {"or_l", 20, 0.40},   {"sci_l", 17, 0.27}, {"al_l", 8, 0.475},
    {"sbal_l", 6, 0.495}, {"cph_l", 2.5, 0.525}, {"ch_l", 13, 0.55}, {"nk_l", 80, 0.93},
};
// clang-format on

constexpr double kMerge = 1e-3;  // breaks closer than this are one knot

// Sorted unique breaks: the landmark values, a free break between each neighbouring pair, and
// the coarse breaks (snapped to a landmark value when they nearly coincide).
std::vector<double> fine_breaks(std::vector<double> values, std::vector<double>& coarse, double lo, double hi) {
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end(), [](double a, double b) { return std::abs(a - b) < kMerge; }),
                 values.end());
    std::vector<double> out;
    for (size_t i = 0; i < values.size(); ++i) {
        out.push_back(values[i]);
        const double next = i + 1 < values.size() ? values[i + 1] : hi + (values.front() - lo);
        out.push_back(0.5 * (values[i] + next));
    }
    // Bring everything into [lo, hi).
    for (double& v : out) v = v >= hi - kMerge ? v - (hi - lo) : v;
    for (double& c : coarse) {
        if (c <= lo || c >= hi) continue;  // the ends are fixed
        auto nearest = std::min_element(out.begin(), out.end(),
                                        [&](double a, double b) { return std::abs(a - c) < std::abs(b - c); });
        if (nearest != out.end() && std::abs(*nearest - c) < 0.02) c = *nearest;
        else out.push_back(c);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end(), [](double a, double b) { return std::abs(a - b) < kMerge; }), out.end());
    if (out.front() > lo + kMerge) out.insert(out.begin(), lo);
    else out.front() = lo;
    if (out.back() >= hi - kMerge) out.back() = hi;
    else out.push_back(hi);
    return out;
}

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
    l.fine_u = fine_breaks(us, l.coarse_u, 0.0, 1.0);
    std::vector<double> ws_all = ws;
    ws_all.push_back(0.0);
    l.fine_w = fine_breaks(ws_all, l.coarse_w, 0.0, 1.0);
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

}  // namespace kao
