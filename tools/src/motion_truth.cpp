// The expression truth measure (motion_truth.h): the face's vertices and the motion comparison.
#include "motion_truth.h"
#include "face/face_layout.h"
#include <algorithm>
#include <cmath>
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

double ratio(double error, double largest) {
    if (largest > 0) return error / largest;
    return error > 0 ? std::numeric_limits<double>::infinity() : 0.0;
}

}  // namespace

MotionFigures compare_motion(const std::vector<Vec3d>& kao_motion, const std::vector<Vec3d>& model_motion) {
    if (kao_motion.size() != model_motion.size() || model_motion.empty())
        throw std::invalid_argument("compare_motion: the two motions must be of the same vertices, and some");
    MotionFigures f;
    f.vertices = model_motion.size();
    for (const Vec3d& d : model_motion) f.largest = std::max(f.largest, d.length());
    double sum = 0, moving_sum = 0, still_sum = 0;
    for (size_t k = 0; k < model_motion.size(); ++k) {
        const double e = (kao_motion[k] - model_motion[k]).length();
        sum += e;
        still_sum += model_motion[k].length();
        if (model_motion[k].length() > kMovingShare * f.largest) moving_sum += e, ++f.moving;
    }
    f.mean_error = sum / double(f.vertices);
    f.mean_error_over_largest = ratio(f.mean_error, f.largest);
    f.still_mean_over_largest = ratio(still_sum / double(f.vertices), f.largest);
    f.moving_mean_error_over_largest = f.moving ? ratio(moving_sum / double(f.moving), f.largest) : 0.0;
    return f;
}

}  // namespace kao
