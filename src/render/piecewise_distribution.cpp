// Piecewise-constant distributions: the CDF as running sums of the weights (not normalised, so a
// run of zero-weight cells keeps exactly equal sums and is never chosen), inverted by binary
// search and linear interpolation inside the cell found.
#include "render/piecewise_distribution.h"
#include <algorithm>
#include <cmath>

namespace kao {

namespace {
constexpr float kBelowOne = 0x1.fffffep-1f;  // the largest float below 1
}

Distribution1D::Distribution1D(std::vector<double> weights) : weights_(std::move(weights)) {
    if (weights_.empty()) weights_ = {1.0};
    double total = 0;
    for (double& w : weights_) {
        w = std::isfinite(w) ? std::max(0.0, w) : 0.0;
        total += w;
    }
    if (!(total > 0)) {
        std::fill(weights_.begin(), weights_.end(), 1.0);
        total = double(weights_.size());
    }
    prefix_.assign(weights_.size() + 1, 0.0);
    for (size_t i = 0; i < weights_.size(); ++i) prefix_[i + 1] = prefix_[i] + weights_[i];
    mean_ = prefix_.back() / double(weights_.size());
}

Distribution1D::Sample Distribution1D::sample(float u) const {
    const double total = prefix_.back();
    const double target = std::clamp(double(u), 0.0, double(kBelowOne)) * total;
    // The last cell whose running sum is <= target: a zero-weight cell has the same sum as the
    // next one, so it is stepped over.
    const auto it = std::upper_bound(prefix_.begin(), prefix_.end(), target);
    const int n = size();
    const int cell = std::clamp(int(it - prefix_.begin()) - 1, 0, n - 1);
    const double w = weights_[size_t(cell)];
    const double within = w > 0 ? std::clamp((target - prefix_[size_t(cell)]) / w, 0.0, 1.0) : 0.5;
    Sample s;
    s.x = std::min(float((cell + within) / n), kBelowOne);
    s.cell = cell;
    s.pdf = cell_pdf(cell);
    return s;
}

float Distribution1D::pdf(float x) const {
    const int n = size();
    return cell_pdf(std::clamp(int(std::floor(x * float(n))), 0, n - 1));
}

namespace {
// Each row's total weight: the marginal distribution's weights.
std::vector<double> row_totals(const std::vector<double>& weights, int width, int height) {
    std::vector<double> totals(size_t(height), 0.0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const double w = weights[size_t(y) * size_t(width) + size_t(x)];
            if (std::isfinite(w) && w > 0) totals[size_t(y)] += w;
        }
    return totals;
}
}  // namespace

Distribution2D::Distribution2D(const std::vector<double>& weights, int width, int height)
    : width_(width), height_(height), marginal_(row_totals(weights, width, height)) {
    rows_.reserve(size_t(height));
    for (int y = 0; y < height; ++y) {
        const auto first = weights.begin() + std::ptrdiff_t(size_t(y) * size_t(width));
        rows_.emplace_back(std::vector<double>(first, first + width));
    }
}

Distribution2D::Sample Distribution2D::sample(const Vec2f& u) const {
    const Distribution1D::Sample row = marginal_.sample(u.y);
    const Distribution1D::Sample col = rows_[size_t(row.cell)].sample(u.x);
    return Sample{Vec2f(col.x, row.x), row.pdf * col.pdf};
}

float Distribution2D::pdf(const Vec2f& p) const {
    const int y = std::clamp(int(std::floor(p.y * float(height_))), 0, height_ - 1);
    return marginal_.cell_pdf(y) * rows_[size_t(y)].pdf(p.x);
}

}  // namespace kao
