// The head-model fit: alternating similarity and linear (c, e) solves.
#include "face/head_fit.h"
#include "base/error.h"
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kao {

namespace {

using Vec3e = Eigen::Vector3d;

// One feature point and its landmark on the model: X_k(z) = mu + basis * z, z = [c; e].
struct LandmarkRow {
    const FeaturePoint* point;
    Vec3e mu;
    Eigen::Matrix<double, 3, Eigen::Dynamic> basis;
};

Vec3e to_eigen(const Vec3d& v) { return Vec3e(v.x, v.y, v.z); }

std::vector<LandmarkRow> landmark_rows(const HeadModel& m, const std::vector<FeaturePoint>& points, int modes,
                                       const std::vector<int>& shapes) {
    std::vector<LandmarkRow> rows;
    for (const FeaturePoint& p : points) {
        const auto it = m.landmarks.find(p.name);
        if (it == m.landmarks.end() || p.known == 0) continue;
        LandmarkRow r{&p, Vec3e::Zero(), Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, modes + int(shapes.size()))};
        for (size_t k = 0; k < it->second.vertices.size(); ++k) {
            const int v = it->second.vertices[k];
            const double w = it->second.weights[k];
            r.mu += w * m.neutral.segment<3>(3 * v);
            r.basis.leftCols(modes) += w * m.identity.block(3 * v, 0, 3, modes).cast<double>();
            for (size_t j = 0; j < shapes.size(); ++j)
                r.basis.col(modes + int(j)) += w * m.expression.block(3 * v, shapes[j], 3, 1).cast<double>();
        }
        rows.push_back(std::move(r));
    }
    return rows;
}

bool known_axis(const FeaturePoint& p, int a) { return p.known & (1u << a); }

// The similarity mapping the model's landmarks onto the points; a one-photo point's unknown
// coordinates are taken from the current similarity's prediction (so they neither pull nor push).
void fit_similarity(const std::vector<LandmarkRow>& rows, const Eigen::VectorXd& z, FittedHead& h) {
    Eigen::Matrix3Xd src(3, rows.size()), dst(3, rows.size());
    for (size_t k = 0; k < rows.size(); ++k) {
        const Vec3e x = rows[k].mu + rows[k].basis * z;
        const Vec3e predicted = h.scale * h.rotation * x + to_eigen(h.translation);
        const Vec3e target = to_eigen(rows[k].point->position);
        src.col(long(k)) = x;
        for (int a = 0; a < 3; ++a) dst(a, long(k)) = known_axis(*rows[k].point, a) ? target[a] : predicted[a];
    }
    const Eigen::Matrix4d t = Eigen::umeyama(src, dst, true);
    h.scale = t.block<3, 1>(0, 0).norm();
    h.rotation = t.block<3, 3>(0, 0) / h.scale;
    h.translation = Vec3d(t(0, 3), t(1, 3), t(2, 3));
}

// One linear term of the (c, e) solve: weight * (J z - r)^2.
struct LinearTerm {
    Eigen::RowVectorXd J;
    double r = 0, weight = 0;
};

// The landmarks' terms on their known axes, under the similarity.
void landmark_terms(const std::vector<LandmarkRow>& rows, const FittedHead& h, const HeadFitOptions& o,
                    std::vector<LinearTerm>& out) {
    const double sigma = o.landmark_sigma_cm * h.scale;
    for (const LandmarkRow& r : rows) {
        const Eigen::MatrixXd J = h.scale * h.rotation * r.basis;
        const Vec3e res = to_eigen(r.point->position) - to_eigen(h.translation) - h.scale * h.rotation * r.mu;
        for (int a = 0; a < 3; ++a)
            if (known_axis(*r.point, a)) out.push_back({J.row(a), res[a], 1.0 / (sigma * sigma)});
    }
}

// A vertex's rows of the fitted basis [identity modes, chosen shapes] (3 x n).
Eigen::MatrixXd vertex_basis(const HeadModel& m, int v, int modes, const std::vector<int>& shapes) {
    Eigen::MatrixXd b(3, modes + long(shapes.size()));
    b.leftCols(modes) = m.identity.block(3 * v, 0, 3, modes).cast<double>();
    for (size_t j = 0; j < shapes.size(); ++j) b.col(modes + long(j)) = m.expression.block(3 * v, shapes[j], 3, 1).cast<double>();
    return b;
}

// Where the outline may pull: below the crown and above the neck's lowest feature point (the
// shoulders are not the head), and for the front photo not at the ears' heights (the photo's
// ears are not the model's).
struct OutlineBand {
    double neck = -1e300, ear_low = 1e300, ear_high = -1e300;
    bool admits(const OutlineSample& s) const { return s.y > neck && (s.axis != 0 || s.y < ear_low || s.y > ear_high); }
};

OutlineBand outline_band(const HeadModel& m, const std::vector<FeaturePoint>& points, const Eigen::VectorXd& shape,
                         const FittedHead& h) {
    OutlineBand b;
    for (const FeaturePoint& p : points)
        if (p.name.rfind("nk", 0) == 0 && known_axis(p, 1)) b.neck = std::max(b.neck, p.position.y);
    const double chin = m.landmark(shape, "me").y;
    for (int v = 0; v < m.vertex_count; ++v) {
        if (m.charted[size_t(v)] || m.vertex(shape, v).y < chin) continue;  // the ears: uncharted, above the chin
        const double y = h.to_world(m.vertex(shape, v)).y;
        b.ear_low = std::min(b.ear_low, y);
        b.ear_high = std::max(b.ear_high, y);
    }
    return b;
}

// The outline's contacts: for each sample, of the charted vertices of the current head within half
// the band of the sample's edge point along the edge, the one outermost along the edge's normal
// (chosen again every iteration, as ICP does), to be pulled onto the edge across it.
std::vector<OutlineContact> outline_contacts(const HeadModel& m, const std::vector<FeaturePoint>& points,
                                             const std::vector<OutlineSample>& samples, const Eigen::VectorXd& shape,
                                             const FittedHead& h, const HeadFitOptions& o) {
    std::vector<OutlineContact> out;
    if (samples.empty() || m.charted.empty()) return out;
    const OutlineBand band = outline_band(m, points, shape, h);
    std::vector<Vec3d> world(size_t(m.vertex_count));
    for (int v = 0; v < m.vertex_count; ++v) world[size_t(v)] = h.to_world(m.vertex(shape, v));
    const double half = 0.5 * o.outline_band_cm * h.scale;
    for (const OutlineSample& s : samples) {
        if (!band.admits(s)) continue;
        // In the photo's plane: n the normal, t the edge's direction, p the edge point.
        const double na = s.normal_axis, ny = s.normal_y;
        auto across = [&](const Vec3d& q) { return na * (q[s.axis] - s.value) + ny * (q.y - s.y); };
        auto along = [&](const Vec3d& q) { return -ny * (q[s.axis] - s.value) + na * (q.y - s.y); };
        int best = -1;
        for (int v = 0; v < m.vertex_count; ++v) {
            if (!m.charted[size_t(v)] || std::abs(along(world[size_t(v)])) > half) continue;
            if (best < 0 || across(world[size_t(v)]) > across(world[size_t(best)])) best = v;
        }
        if (best < 0) continue;
        OutlineContact c{best, Vec3d(0.0), na * s.value + ny * s.y};
        c.normal[s.axis] = na;
        c.normal.y = ny;
        out.push_back(c);
    }
    return out;
}

// The outline's terms: each contact's miss across its edge, normal . X_v(z) - offset.
void outline_terms(const HeadModel& m, const std::vector<OutlineContact>& contacts, const FittedHead& h, int modes,
                   const std::vector<int>& shapes, const HeadFitOptions& o, std::vector<LinearTerm>& out) {
    const double sigma = o.outline_sigma_cm * h.scale;
    for (const OutlineContact& c : contacts) {
        const Vec3e n = to_eigen(c.normal);
        const Eigen::MatrixXd J = h.scale * h.rotation * vertex_basis(m, c.vertex, modes, shapes);
        const Vec3e base = to_eigen(h.translation) + h.scale * h.rotation * m.neutral.segment<3>(3 * c.vertex);
        out.push_back({n.transpose() * J, c.offset - n.dot(base), 1.0 / (sigma * sigma)});
    }
}

// Given the similarity, the regularised least squares in z with the expression weights (from
// index `modes` on) held in [0, 1]: any weight outside is fixed at its bound and the rest solved
// again, until all are inside.
Eigen::VectorXd solve_coefficients(const std::vector<LinearTerm>& terms, int n, int modes, const HeadFitOptions& o) {
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
    for (const LinearTerm& t : terms) {
        H.noalias() += t.weight * t.J.transpose() * t.J;
        g.noalias() += t.weight * t.J.transpose() * t.r;
    }
    for (int i = 0; i < n; ++i) H(i, i) += i < modes ? 1.0 : 1.0 / (o.expression_sigma * o.expression_sigma);
    std::vector<char> fixed(size_t(n), 0);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
    for (int round = 0; round <= n - modes; ++round) {
        std::vector<int> free;
        for (int i = 0; i < n; ++i)
            if (!fixed[size_t(i)]) free.push_back(i);
        Eigen::MatrixXd Hf(free.size(), free.size());
        Eigen::VectorXd gf(free.size());
        for (size_t a = 0; a < free.size(); ++a) {
            gf[long(a)] = g[free[a]];
            for (int i = 0; i < n; ++i)
                if (fixed[size_t(i)]) gf[long(a)] -= H(free[a], i) * z[i];
            for (size_t b = 0; b < free.size(); ++b) Hf(long(a), long(b)) = H(free[a], free[b]);
        }
        const Eigen::VectorXd zf = Hf.ldlt().solve(gf);
        bool inside = true;
        for (size_t a = 0; a < free.size(); ++a) {
            const int i = free[a];
            z[i] = zf[long(a)];
            if (i >= modes && (z[i] < 0 || z[i] > 1)) {
                z[i] = std::clamp(z[i], 0.0, 1.0);
                fixed[size_t(i)] = 1;
                inside = false;
            }
        }
        if (inside) break;
    }
    return z;
}

}  // namespace

Vec3d FittedHead::to_world(const Vec3d& p) const {
    const Vec3e w = scale * rotation * to_eigen(p) + to_eigen(translation);
    return Vec3d(w[0], w[1], w[2]);
}

FittedHead fit_head(const HeadModel& m, const std::vector<FeaturePoint>& points, const std::vector<OutlineSample>& outline,
                    const HeadFitOptions& o) {
    const int modes = std::min(o.identity_modes, int(m.identity.cols()));
    std::vector<int> shapes;
    for (const std::string& name : o.expressions)
        if (const int k = m.expression_index(name); k >= 0) shapes.push_back(k);
    const std::vector<LandmarkRow> rows = landmark_rows(m, points, modes, shapes);
    int both = 0;
    for (const LandmarkRow& r : rows) both += r.point->known == kKnownAll;
    if (both < 4) throw InputError("", "", "the head model needs at least four feature points seen on both photos");
    FittedHead h;
    Eigen::VectorXd z = Eigen::VectorXd::Zero(modes + long(shapes.size()));
    // A first similarity from the points seen on both photos alone.
    {
        std::vector<LandmarkRow> all;
        for (const LandmarkRow& r : rows)
            if (r.point->known == kKnownAll) all.push_back(r);
        fit_similarity(all, z, h);
    }
    for (int it = 0; it < o.iterations; ++it) {
        fit_similarity(rows, z, h);
        std::vector<LinearTerm> terms;
        landmark_terms(rows, h, o, terms);
        if (it >= 2) {  // the outline once the head is roughly in place
            Eigen::VectorXd ze = Eigen::VectorXd::Zero(m.expression.cols());
            for (size_t j = 0; j < shapes.size(); ++j) ze[shapes[j]] = z[modes + long(j)];
            outline_terms(m, outline_contacts(m, points, outline, m.shape(z.head(modes), ze), h, o), h, modes, shapes, o,
                          terms);
        }
        z = solve_coefficients(terms, int(z.size()), modes, o);
    }
    h.identity = z.head(modes);
    h.expression = Eigen::VectorXd::Zero(m.expression.cols());
    for (size_t j = 0; j < shapes.size(); ++j) h.expression[shapes[j]] = z[modes + long(j)];
    const Eigen::VectorXd shape = m.shape(h.identity, h.expression);
    h.vertices.resize(size_t(m.vertex_count));
    for (int v = 0; v < m.vertex_count; ++v) h.vertices[size_t(v)] = h.to_world(m.vertex(shape, v));
    h.outline_contacts = outline_contacts(m, points, outline, shape, h, o);
    for (const LandmarkRow& r : rows) {
        const Vec3d d = h.to_world(m.landmark(shape, r.point->name)) - r.point->position;
        double sq = 0;
        for (int a = 0; a < 3; ++a) sq += known_axis(*r.point, a) ? d[a] * d[a] : 0;
        h.residuals.push_back({r.point->name, std::sqrt(sq)});
    }
    std::sort(h.residuals.begin(), h.residuals.end(),
              [](const LandmarkResidual& a, const LandmarkResidual& b) { return a.distance > b.distance; });
    if (!h.residuals.empty() && h.residuals[0].distance > o.warning_cm * h.scale) {
        std::string w = "the head model cannot fit these feature points (left and right swapped, or a point on the "
                        "wrong photo?); their distances from the fitted head, in the model's cm:";
        for (size_t k = 0; k < std::min<size_t>(5, h.residuals.size()); ++k) {
            char buf[64];
            std::snprintf(buf, sizeof buf, " %s %.1f", h.residuals[k].name.c_str(), h.residuals[k].distance / h.scale);
            w += buf;
        }
        h.warnings.push_back(w);
    }
    return h;
}

}  // namespace kao
