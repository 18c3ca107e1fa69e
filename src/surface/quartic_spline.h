// QuarticSpline: one parameter direction of the face surface [S3; docs/ARCHITECTURE.md]: a quartic
// B-spline with double interior knots, i.e. a chain of quartic Bezier segments joined C2. Open
// (clamped ends, 2n + 3 control points over n spans) or periodic (closed, 2n control points).
// It gives basis values, each span's Bezier extraction, and the exact refinement onto a finer
// knot set, all as sparse matrices with exact zeros, so that distant control points never see a
// change even by rounding (the bit-for-bit locality of S3).
#pragma once
#include <cstddef>
#include <vector>

namespace kao {

class QuarticSpline {
public:
    // Span boundaries t_0 < t_1 < ... < t_n (n >= 1 spans; n >= 3 when periodic, where the period
    // is t_n - t_0 and t_n is the same point as t_0).
    QuarticSpline(std::vector<double> breaks, bool periodic);

    int spans() const { return int(breaks_.size()) - 1; }
    int control_count() const { return periodic_ ? 2 * spans() : 2 * spans() + 3; }
    bool periodic() const { return periodic_; }
    const std::vector<double>& breaks() const { return breaks_; }

    // The five control points that act on span k, in order (indices already wrapped if periodic).
    int active(int span, int a) const;
    // The span holding parameter t (the last span for t = t_n).
    int span_of(double t) const;
    // The five nonzero basis values at t on its span (weights of active(span, 0..4)).
    void basis(double t, int span, double out[5]) const;
    // Bezier extraction of span k: bezier point r = sum_a extraction(k)[r][a] * P[active(k, a)].
    const std::vector<double>& extraction(int span) const { return extraction_[size_t(span)]; }  // 25, row-major

    // The Greville abscissa of control point i: where it acts most (for initialising from a shape).
    double greville(int i) const;

    // Refinement onto `finer` (same ends and periodicity, every break of this one among its
    // breaks): fine control point j = sum_i T[j][i] * P[i]; as rows of (index, weight) pairs.
    struct Row {
        std::vector<int> index;
        std::vector<double> weight;
    };
    std::vector<Row> refinement(const QuarticSpline& finer) const;

    // The knot value of index i of the (unwrapped, for periodic) knot sequence.
    double knot(int i) const;

private:
    int basis_index(int span, int a) const;  // unwrapped basis function index
    void compute_extraction();

    std::vector<double> breaks_;
    bool periodic_;
    std::vector<std::vector<double>> extraction_;
};

}  // namespace kao
