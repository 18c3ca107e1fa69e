// BiquarticPatch evaluation, subdivision and degree elevation [S3].
#include "surface/biquartic_patch.h"
#include "surface/bernstein.h"
#include <cmath>
#include <limits>
#include <vector>

namespace kao {

namespace {
using Row = std::array<Vec3d, 5>;

// Split one quartic control polygon at t into left and right polygons (de Casteljau).
void split_quartic(const Row& c, double t, Row& left, Row& right) {
    Row tmp = c;
    left[0] = tmp[0];
    right[4] = tmp[4];
    for (int level = 1; level < 5; ++level) {
        for (int i = 0; i < 5 - level; ++i) tmp[i] = tmp[i] * (1.0 - t) + tmp[i + 1] * t;
        left[level] = tmp[0];
        right[4 - level] = tmp[4 - level];
    }
}
}  // namespace

Vec3d evaluate_quartic(const std::array<Vec3d, 5>& c, double t) {
    Row tmp = c;
    for (int level = 1; level < 5; ++level)
        for (int i = 0; i < 5 - level; ++i) tmp[i] = tmp[i] * (1.0 - t) + tmp[i + 1] * t;
    return tmp[0];
}

BiquarticPatch BiquarticPatch::from_bicubic(const std::array<Vec3d, 16>& c) {
    // Elevation of a cubic polygon b0..b3 to a quartic: q_i = (i/4) b_{i-1} + (1 - i/4) b_i.
    auto elevate = [](const std::array<Vec3d, 4>& b) {
        Row q;
        for (int i = 0; i < 5; ++i) {
            const double a = i / 4.0;
            q[i] = (i > 0 ? b[i - 1] * a : Vec3d(0.0)) + (i < 4 ? b[i] * (1.0 - a) : Vec3d(0.0));
        }
        return q;
    };
    std::array<Row, 4> rows;  // elevated in u, one per cubic w index
    for (int j = 0; j < 4; ++j) rows[j] = elevate({c[4 * j], c[1 + 4 * j], c[2 + 4 * j], c[3 + 4 * j]});
    BiquarticPatch p;
    for (int i = 0; i < 5; ++i) {
        const Row col = elevate({rows[0][i], rows[1][i], rows[2][i], rows[3][i]});
        for (int j = 0; j < 5; ++j) p.cp(i, j) = col[j];
    }
    return p;
}

Vec3d BiquarticPatch::evaluate(double u, double w) const {
    const QuarticBasis bu = QuarticBasis::at(u), bw = QuarticBasis::at(w);
    Vec3d p(0.0);
    for (int j = 0; j < 5; ++j) {
        Vec3d row(0.0);
        for (int i = 0; i < 5; ++i) row += cp(i, j) * bu.b[i];
        p += row * bw.b[j];
    }
    return p;
}

PatchSample BiquarticPatch::sample(double u, double w) const {
    const QuarticBasis bu = QuarticBasis::at(u), bw = QuarticBasis::at(w);
    PatchSample s{Vec3d(0.0), Vec3d(0.0), Vec3d(0.0), Vec3d(0.0), Vec3d(0.0), Vec3d(0.0)};
    for (int j = 0; j < 5; ++j) {
        for (int i = 0; i < 5; ++i) {
            const Vec3d& c = cp(i, j);
            s.p += c * (bu.b[i] * bw.b[j]);
            s.pu += c * (bu.d1[i] * bw.b[j]);
            s.pw += c * (bu.b[i] * bw.d1[j]);
            s.puu += c * (bu.d2[i] * bw.b[j]);
            s.puw += c * (bu.d1[i] * bw.d1[j]);
            s.pww += c * (bu.b[i] * bw.d2[j]);
        }
    }
    return s;
}

std::pair<Vec3d, Vec3d> BiquarticPatch::tangents(double u, double w) const {
    const QuarticBasis bu = QuarticBasis::at(u), bw = QuarticBasis::at(w);
    Vec3d pu(0.0), pw(0.0);
    for (int j = 0; j < 5; ++j) {
        for (int i = 0; i < 5; ++i) {
            const Vec3d& c = cp(i, j);
            pu += c * (bu.d1[i] * bw.b[j]);
            pw += c * (bu.b[i] * bw.d1[j]);
        }
    }
    return {pu, pw};
}

Vec3d BiquarticPatch::normal(double u, double w) const {
    const auto [pu, pw] = tangents(u, w);
    Vec3d n = pu.cross(pw);
    const double scale = pu.length2() * pw.length2();
    if (n.length2() > 1e-24 * scale && n.length2() > std::numeric_limits<double>::min())
        return n.normalized();
    // A collapsed edge or corner: step toward the patch centre, where the net is regular. The
    // normal's limit along that path is the surface normal at the degenerate point.
    for (double step = 1e-6; step < 0.1; step *= 10.0) {
        const double uu = u + (u < 0.5 ? step : -step), ww = w + (w < 0.5 ? step : -step);
        const auto [tu, tw] = tangents(uu, ww);
        n = tu.cross(tw);
        if (n.length2() > std::numeric_limits<double>::min()) return n.normalized();
    }
    return Vec3d(0.0, 0.0, 1.0);
}

void BiquarticPatch::evaluate_grid(const double* u, int nu, const double* w, int nw, Vec3d* points,
                                   Vec3d* normals) const {
    std::vector<QuarticBasis> bu(static_cast<size_t>(nu));
    for (int i = 0; i < nu; ++i) bu[i] = QuarticBasis::at(u[i]);
    for (int j = 0; j < nw; ++j) {
        // The quartic in u at this w, and its w-derivative: five control points each.
        const QuarticBasis bw = QuarticBasis::at(w[j]);
        Vec3d row[5], row_dw[5];
        for (int k = 0; k < 5; ++k) {
            row[k] = row_dw[k] = Vec3d(0.0);
            for (int m = 0; m < 5; ++m) {
                row[k] += cp(k, m) * bw.b[m];
                row_dw[k] += cp(k, m) * bw.d1[m];
            }
        }
        for (int i = 0; i < nu; ++i) {
            Vec3d p(0.0), pu(0.0), pw(0.0);
            for (int k = 0; k < 5; ++k) {
                p += row[k] * bu[i].b[k];
                pu += row[k] * bu[i].d1[k];
                pw += row_dw[k] * bu[i].b[k];
            }
            const size_t out = size_t(i) + size_t(nu) * j;
            points[out] = p;
            const Vec3d n = pu.cross(pw);
            const double len2 = n.length2();
            normals[out] = len2 > 1e-24 * pu.length2() * pw.length2() && len2 > std::numeric_limits<double>::min()
                               ? n / std::sqrt(len2)
                               : normal(u[i], w[j]);  // degenerate: the careful path
        }
    }
}

std::pair<BiquarticPatch, BiquarticPatch> BiquarticPatch::split_u(double t) const {
    BiquarticPatch a, b;
    for (int j = 0; j < 5; ++j) {
        Row l, r;
        split_quartic({cp(0, j), cp(1, j), cp(2, j), cp(3, j), cp(4, j)}, t, l, r);
        for (int i = 0; i < 5; ++i) {
            a.cp(i, j) = l[i];
            b.cp(i, j) = r[i];
        }
    }
    return {a, b};
}

std::pair<BiquarticPatch, BiquarticPatch> BiquarticPatch::split_w(double t) const {
    BiquarticPatch a, b;
    for (int i = 0; i < 5; ++i) {
        Row l, r;
        split_quartic({cp(i, 0), cp(i, 1), cp(i, 2), cp(i, 3), cp(i, 4)}, t, l, r);
        for (int j = 0; j < 5; ++j) {
            a.cp(i, j) = l[j];
            b.cp(i, j) = r[j];
        }
    }
    return {a, b};
}

BiquarticPatch BiquarticPatch::sub_patch(double u0, double u1, double w0, double w1) const {
    // Cut at u1, keep the left; then cut that at u0/u1 and keep the right. Same for w.
    BiquarticPatch p = u1 < 1.0 ? split_u(u1).first : *this;
    if (u0 > 0.0) p = p.split_u(u0 / u1).second;
    if (w1 < 1.0) p = p.split_w(w1).first;
    if (w0 > 0.0) p = p.split_w(w0 / w1).second;
    return p;
}

std::array<Vec3d, 5> BiquarticPatch::edge_curve(PatchEdge e) const {
    Row c;
    for (int k = 0; k < 5; ++k) {
        switch (e) {
            case PatchEdge::W0: c[k] = cp(k, 0); break;
            case PatchEdge::U1: c[k] = cp(4, k); break;
            case PatchEdge::W1: c[k] = cp(k, 4); break;
            case PatchEdge::U0: c[k] = cp(0, k); break;
        }
    }
    return c;
}

std::array<Vec3d, 5> BiquarticPatch::iso_curve_u(double w) const {
    Row c;
    for (int i = 0; i < 5; ++i) c[i] = evaluate_quartic({cp(i, 0), cp(i, 1), cp(i, 2), cp(i, 3), cp(i, 4)}, w);
    return c;
}

std::array<Vec3d, 5> BiquarticPatch::iso_curve_w(double u) const {
    Row c;
    for (int j = 0; j < 5; ++j) c[j] = evaluate_quartic({cp(0, j), cp(1, j), cp(2, j), cp(3, j), cp(4, j)}, u);
    return c;
}

Box3d BiquarticPatch::bounds() const {
    Box3d b;
    for (const Vec3d& c : net_) b.extendBy(c);
    return b;
}

BiquarticPatch BiquarticPatch::transformed(const Mat4d& m) const {
    BiquarticPatch p;
    for (int k = 0; k < 25; ++k) p.net_[k] = transform_point(m, net_[k]);
    return p;
}

}  // namespace kao
