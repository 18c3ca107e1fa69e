// Piecewise-constant distributions on [0, 1) and [0, 1)^2, sampled by inverting their CDFs: the
// importance sampling of tabulated functions (an environment image's texels). A cell's
// probability is proportional to its weight; densities are with respect to the unit interval or
// square, so a cell of weight w has density w / (mean weight).
#pragma once
#include "base/math.h"
#include <vector>

namespace kao {

class Distribution1D {
public:
    // Non-negative weights, one per cell; all zero (or none positive) gives the uniform density.
    explicit Distribution1D(std::vector<double> weights);

    struct Sample {
        float x;      // in [0, 1)
        float pdf;    // density at x
        int cell;     // the cell x lies in
    };
    // The inverse CDF at u in [0, 1): cells of zero weight are never returned.
    Sample sample(float u) const;
    float pdf(float x) const;  // density at x in [0, 1]
    float cell_pdf(int cell) const { return float(weights_[size_t(cell)] / mean_); }
    int size() const { return int(weights_.size()); }

private:
    std::vector<double> weights_;
    std::vector<double> prefix_;  // size + 1 running sums of the weights, from 0 to the total
    double mean_ = 1;
};

// A 2D distribution over `width` x `height` cells (row-major, row 0 at y = 0): a marginal over
// rows (each row's total weight) and a conditional distribution within each row.
class Distribution2D {
public:
    Distribution2D(const std::vector<double>& weights, int width, int height);

    struct Sample {
        Vec2f p;    // in [0, 1)^2: x along a row, y across the rows
        float pdf;  // density at p over the unit square
    };
    Sample sample(const Vec2f& u) const;
    float pdf(const Vec2f& p) const;
    int width() const { return width_; }
    int height() const { return height_; }

private:
    int width_, height_;
    std::vector<Distribution1D> rows_;
    Distribution1D marginal_;
};

}  // namespace kao
