// QuarticSpline: knots, basis (Cox-de Boor), Bezier extraction and exact refinement.
#include "surface/quartic_spline.h"
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kao {

namespace {
constexpr int kDegree = 4;
constexpr double kZero = 1e-12;  // refinement weights below this are exact zeros in theory

// The inverse of the quartic Bernstein matrix at t = 0, 1/4, 1/2, 3/4, 1.
const Eigen::Matrix<double, 5, 5>& inverse_bernstein() {
    static const Eigen::Matrix<double, 5, 5> inv = [] {
        Eigen::Matrix<double, 5, 5> m;
        const double c[5] = {1, 4, 6, 4, 1};
        for (int q = 0; q < 5; ++q)
            for (int r = 0; r < 5; ++r) {
                const double t = q / 4.0;
                m(q, r) = c[r] * std::pow(t, r) * std::pow(1 - t, 4 - r);
            }
        return Eigen::Matrix<double, 5, 5>(m.inverse());
    }();
    return inv;
}
}  // namespace

QuarticSpline::QuarticSpline(std::vector<double> breaks, bool periodic)
    : breaks_(std::move(breaks)), periodic_(periodic) {
    if (breaks_.size() < 2 || (periodic_ && breaks_.size() < 4))
        throw std::invalid_argument("QuarticSpline: too few spans");
    for (size_t i = 1; i < breaks_.size(); ++i)
        if (!(breaks_[i] > breaks_[i - 1])) throw std::invalid_argument("QuarticSpline: breaks must increase");
    compute_extraction();
}

double QuarticSpline::knot(int i) const {
    const int n = spans();
    if (!periodic_) {
        if (i <= kDegree) return breaks_.front();
        if (i >= 2 * n + 3) return breaks_.back();
        return breaks_[size_t((i - 3) / 2)];
    }
    const double period = breaks_.back() - breaks_.front();
    const int k = i >= 0 ? i / 2 : -((-i + 1) / 2);  // floor(i / 2)
    const int q = k >= 0 ? k / n : -((-k + n - 1) / n);  // floor(k / n)
    return breaks_[size_t(k - q * n)] + q * period;
}

int QuarticSpline::basis_index(int span, int a) const {
    return periodic_ ? 2 * span - 3 + a : 2 * span + a;
}

int QuarticSpline::active(int span, int a) const {
    const int j = basis_index(span, a);
    if (!periodic_) return j;
    const int m = control_count();
    return ((j % m) + m) % m;
}

int QuarticSpline::span_of(double t) const {
    if (periodic_) {
        const double period = breaks_.back() - breaks_.front();
        t = breaks_.front() + std::fmod(std::fmod(t - breaks_.front(), period) + period, period);
    }
    const auto it = std::upper_bound(breaks_.begin(), breaks_.end(), t);
    const int k = int(it - breaks_.begin()) - 1;
    return std::clamp(k, 0, spans() - 1);
}

void QuarticSpline::basis(double t, int span, double out[5]) const {
    // Cox-de Boor on the knot interval [knot(m), knot(m + 1)) of this span.
    const int m = basis_index(span, kDegree);
    if (periodic_) {
        // Bring t into this span's period.
        const double period = breaks_.back() - breaks_.front();
        const double lo = knot(m);
        while (t < lo - 1e-12 * period) t += period;
        while (t > knot(m + 1) + 1e-12 * period) t -= period;
    }
    double left[5], right[5];
    out[0] = 1.0;
    for (int j = 1; j <= kDegree; ++j) {
        left[j] = t - knot(m + 1 - j);
        right[j] = knot(m + j) - t;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            const double temp = out[r] / (right[r + 1] + left[j - r]);
            out[r] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        out[j] = saved;
    }
}

void QuarticSpline::compute_extraction() {
    // Each active basis function is a quartic on the span: sample it at five points and convert
    // to Bernstein coefficients.
    extraction_.assign(size_t(spans()), std::vector<double>(25, 0.0));
    for (int k = 0; k < spans(); ++k) {
        const double t0 = breaks_[size_t(k)], h = breaks_[size_t(k + 1)] - t0;
        Eigen::Matrix<double, 5, 5> values;
        for (int q = 0; q < 5; ++q) {
            double b[5];
            basis(q == 4 ? t0 + h : t0 + h * q / 4.0, k, b);
            for (int a = 0; a < 5; ++a) values(q, a) = b[a];
        }
        const Eigen::Matrix<double, 5, 5> coef = inverse_bernstein() * values;
        for (int r = 0; r < 5; ++r)
            for (int a = 0; a < 5; ++a) extraction_[size_t(k)][size_t(5 * r + a)] = std::abs(coef(r, a)) < kZero ? 0.0 : coef(r, a);
    }
}

double QuarticSpline::greville(int i) const {
    double s = 0;
    for (int r = 1; r <= kDegree; ++r) s += knot(i + r);
    double g = s / kDegree;
    if (periodic_) {
        const double period = breaks_.back() - breaks_.front();
        g = breaks_.front() + std::fmod(std::fmod(g - breaks_.front(), period) + period, period);
    }
    return g;
}

std::vector<QuarticSpline::Row> QuarticSpline::refinement(const QuarticSpline& fine) const {
    // Collocation at the fine Greville points: the fine space holds every coarse function, so the
    // solve is exact; weights below kZero are exact zeros in theory and are stored as such.
    const int nf = fine.control_count(), nc = control_count();
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(nf, nf), b = Eigen::MatrixXd::Zero(nf, nc);
    for (int g = 0; g < nf; ++g) {
        const double x = fine.greville(g);
        double w[5];
        const int fs = fine.span_of(x);
        fine.basis(x, fs, w);
        for (int k = 0; k < 5; ++k) a(g, fine.active(fs, k)) += w[k];
        const int cs = span_of(x);
        basis(x, cs, w);
        for (int k = 0; k < 5; ++k) b(g, active(cs, k)) += w[k];
    }
    const Eigen::MatrixXd t = a.fullPivLu().solve(b);
    std::vector<Row> rows(static_cast<size_t>(nf));
    for (int j = 0; j < nf; ++j)
        for (int i = 0; i < nc; ++i)
            if (std::abs(t(j, i)) >= kZero) {
                rows[size_t(j)].index.push_back(i);
                rows[size_t(j)].weight.push_back(t(j, i));
            }
    return rows;
}

}  // namespace kao
