// The expression truth measure (motion_truth.h): the face's vertices and the motion comparison.
#include "motion_truth.h"
#include "face/face_layout.h"
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

namespace kao {

bool in_truth_face(const Vec2d& uw) {
    const FaceLayout& layout = face_layout();
    const double w0 = layout.node.at("tr").y, w1 = layout.node.at("me").y;
    return std::abs(uw.x - 0.5) <= 70.0 / 360.0 && uw.y >= w0 && uw.y <= w1;
}

std::vector<int> truth_face_vertices(const HeadModel& m) {
    std::vector<int> out;
    for (int v = 0; v < m.vertex_count; ++v)
        if (size_t(v) < m.charted.size() && m.charted[size_t(v)] && in_truth_face(m.chart[size_t(v)])) out.push_back(v);
    return out;
}

namespace {

// Each vertex's edge count to the nearest of `sources` (INT_MAX where none is reached).
std::vector<int> hops_from(const std::vector<std::vector<int>>& neighbours, const std::vector<int>& sources) {
    std::vector<int> hops(neighbours.size(), std::numeric_limits<int>::max());
    std::deque<int> queue;
    for (int v : sources) hops[size_t(v)] = 0, queue.push_back(v);
    while (!queue.empty()) {
        const int v = queue.front();
        queue.pop_front();
        for (int n : neighbours[size_t(v)])
            if (hops[size_t(n)] == std::numeric_limits<int>::max()) hops[size_t(n)] = hops[size_t(v)] + 1, queue.push_back(n);
    }
    return hops;
}

double ratio(double error, double largest) {
    if (largest > 0) return error / largest;
    return error > 0 ? std::numeric_limits<double>::infinity() : 0.0;
}

}  // namespace

std::vector<int> margin_sides(const HeadModel& m, const std::vector<int>& loop) {
    std::vector<int> sides(size_t(m.vertex_count), -1);
    if (loop.size() < 4) return sides;
    size_t a = 0, b = 0;  // the corners
    for (size_t k = 0; k < loop.size(); ++k) {
        if (m.vertex(m.neutral, loop[k]).x < m.vertex(m.neutral, loop[a]).x) a = k;
        if (m.vertex(m.neutral, loop[k]).x > m.vertex(m.neutral, loop[b]).x) b = k;
    }
    std::vector<int> arc[2];  // from a to b along the loop, and from b back to a; corners left out
    double mean_y[2] = {0, 0};
    for (size_t k = (a + 1) % loop.size(); k != b; k = (k + 1) % loop.size()) arc[0].push_back(loop[k]);
    for (size_t k = (b + 1) % loop.size(); k != a; k = (k + 1) % loop.size()) arc[1].push_back(loop[k]);
    if (arc[0].empty() || arc[1].empty()) return sides;
    for (int k = 0; k < 2; ++k) {
        for (int v : arc[k]) mean_y[k] += m.vertex(m.neutral, v).y / double(arc[k].size());
    }
    if (mean_y[0] < mean_y[1]) std::swap(arc[0], arc[1]);  // arc[0] the upper
    std::vector<std::vector<int>> neighbours(size_t(m.vertex_count));
    for (const std::array<int, 3>& t : m.triangles)
        for (int k = 0; k < 3; ++k) {
            neighbours[size_t(t[size_t(k)])].push_back(t[size_t((k + 1) % 3)]);
            neighbours[size_t(t[size_t((k + 1) % 3)])].push_back(t[size_t(k)]);
        }
    const std::vector<int> upper = hops_from(neighbours, arc[0]), lower = hops_from(neighbours, arc[1]);
    for (size_t v = 0; v < sides.size(); ++v)
        if (upper[v] != lower[v]) sides[v] = upper[v] < lower[v] ? 0 : 1;
    return sides;
}

MotionFigures compare_motion(const std::vector<Vec3d>& kao_motion, const std::vector<Vec3d>& model_motion) {
    if (kao_motion.size() != model_motion.size() || model_motion.empty())
        throw std::invalid_argument("compare_motion: the two motions must be of the same vertices, and some");
    MotionFigures f;
    f.vertices = model_motion.size();
    for (const Vec3d& d : model_motion) f.largest = std::max(f.largest, d.length());
    double sum = 0, moving_sum = 0, still_sum = 0, still_moving_sum = 0;
    for (size_t k = 0; k < model_motion.size(); ++k) {
        const double e = (kao_motion[k] - model_motion[k]).length();
        sum += e;
        still_sum += model_motion[k].length();
        if (e > f.largest_error) f.largest_error = e, f.largest_error_at = k;
        if (model_motion[k].length() > kMovingShare * f.largest)
            moving_sum += e, still_moving_sum += model_motion[k].length(), ++f.moving;
    }
    f.mean_error = sum / double(f.vertices);
    f.mean_error_over_largest = ratio(f.mean_error, f.largest);
    f.still_mean_over_largest = ratio(still_sum / double(f.vertices), f.largest);
    f.moving_mean_error_over_largest = f.moving ? ratio(moving_sum / double(f.moving), f.largest) : 0.0;
    f.still_moving_mean_over_largest = f.moving ? ratio(still_moving_sum / double(f.moving), f.largest) : 0.0;
    return f;
}

}  // namespace kao
