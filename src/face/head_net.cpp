// HeadNetFitter: the sparse normal equations of the fitted head's net, factored once.
#include "face/head_net.h"
#include "base/error.h"
#include "face/face_layout.h"
#include "face/head_model.h"
#include "face/neck_end.h"
#include "face/openings.h"
#include <cmath>

namespace kao {

HeadNetFitter::Basis HeadNetFitter::basis_at(const Vec2d& uw) const {
    const SplineSurface::Support s = grid_.support(uw.x, uw.y);
    Basis out;
    for (int b = 0; b < 5; ++b)
        for (int a = 0; a < 5; ++a) {
            const double wgt = s.wu[a] * s.ww[b];
            if (wgt == 0) continue;
            if (s.j[b] == 0) out.pole += wgt;
            else out.unknowns.push_back({s.i[a] + grid_.nu() * (s.j[b] - 1), wgt});  // row 0 is the pole
        }
    return out;
}

HeadNetFitter::HeadNetFitter(const std::vector<Vec2d>& chart, const std::vector<char>& charted, double bending,
                             double landmark_weight, double pull_weight)
    : grid_(fine_grid()), pull_weight_(pull_weight) {
    const int nu = grid_.nu(), nw = grid_.nw();
    unknowns_ = nu * (nw - 1);  // row 0 is the pole
    auto index = [nu](int i, int j) { return i + nu * (j - 1); };
    std::vector<Eigen::Triplet<double>> normal;
    auto add_row = [&](int id, const Vec2d& uw, double weight) {
        Basis basis = basis_at(uw);
        Row r{id, std::move(basis.unknowns), basis.pole, std::sqrt(weight)};
        r.pole *= r.root_weight;
        for (auto& u : r.unknowns) u.second *= r.root_weight;
        for (const auto& [p, wp] : r.unknowns)
            for (const auto& [q, wq] : r.unknowns) normal.emplace_back(p, q, wp * wq);
        rows_.push_back(std::move(r));
    };
    for (size_t v = 0; v < chart.size(); ++v)
        if (charted[v]) add_row(int(v), chart[v], 1.0);
    SeamLandmark seam;
    for (const auto& [name, uw] : face_layout().node) {
        if (name == "v" || seam_landmark(name, seam)) continue;  // the pole; the seams' own sides
        add_row(-1 - int(landmark_names_.size()), uw, landmark_weight);
        landmark_names_.push_back(name);
    }
    // Bending: (c[k-1] - 2 c[k] + c[k+1]) around each row (periodic) and down each column (the
    // pole standing in for row 0).
    std::vector<Eigen::Triplet<double>> pole_terms;
    auto add_stencil = [&](const std::array<int, 3>& k, bool first_is_pole) {
        const double c[3] = {1, -2, 1};
        for (int a = 0; a < 3; ++a) {
            if (a == 0 && first_is_pole) continue;
            for (int b = 0; b < 3; ++b) {
                if (b == 0 && first_is_pole) pole_terms.emplace_back(k[size_t(a)], 0, bending * c[a] * c[b]);
                else normal.emplace_back(k[size_t(a)], k[size_t(b)], bending * c[a] * c[b]);
            }
        }
    };
    for (int j = 1; j < nw; ++j)
        for (int i = 0; i < nu; ++i) add_stencil({index((i + nu - 1) % nu, j), index(i, j), index((i + 1) % nu, j)}, false);
    for (int j = 1; j + 1 < nw; ++j)
        for (int i = 0; i < nu; ++i) add_stencil({j == 1 ? -1 : index(i, j - 1), index(i, j), index(i, j + 1)}, j == 1);
    Eigen::SparseMatrix<double> n(unknowns_, unknowns_);
    n.setFromTriplets(normal.begin(), normal.end());
    bending_pole_.resize(unknowns_, 1);
    bending_pole_.setFromTriplets(pole_terms.begin(), pole_terms.end());
    // The crown's first row is the pole plus two free vectors, pole + a cos(2 pi g) + b sin(2 pi g)
    // at each column's Greville abscissa g: a ring in a plane through the pole, so the surface
    // has one tangent plane there (G1). Left free, the row bent the crown into a cone with
    // ridges running off its point (issue 27).
    std::vector<Eigen::Triplet<double>> reduce;
    for (int i = 0; i < nu; ++i) {
        const double angle = 2 * kPi * grid_.u().greville(i);
        reduce.emplace_back(index(i, 1), 0, std::cos(angle));
        reduce.emplace_back(index(i, 1), 1, std::sin(angle));
    }
    for (int k = nu; k < unknowns_; ++k) reduce.emplace_back(k, 2 + k - nu, 1.0);
    reduce_.resize(unknowns_, 2 + unknowns_ - nu);
    reduce_.setFromTriplets(reduce.begin(), reduce.end());
    Eigen::VectorXd first_row = Eigen::VectorXd::Zero(unknowns_);
    first_row.head(nu).setOnes();
    pole_column_ = n * first_row + Eigen::VectorXd(bending_pole_);
    const Eigen::SparseMatrix<double> reduced = reduce_.transpose() * n * reduce_;
    solver_.compute(reduced);
    if (solver_.info() != Eigen::Success) throw RenderError("the head net's normal equations could not be factored");
}

Eigen::MatrixXd HeadNetFitter::full(const Eigen::MatrixXd& y, const Vec3d& pole) const {
    Eigen::MatrixXd x = reduce_ * y;
    for (int i = 0; i < grid_.nu(); ++i) x.row(i) += Eigen::RowVector3d(pole.x, pole.y, pole.z);
    return x;
}

// The pulls' rows w_k (n_k . S(uw_k) - offset_k)^2 added to the solved x (unknowns x 3) = N^-1 B:
// with a_k the pull's basis row, Z = N^-1 [a_k], G_kj = (a_k . Z_j)(n_k . n_j) and r_k the pull's
// miss on x, the solution of the larger system is x - sum_k lambda_k Z_k n_k^T with
// (W^-1 + G) lambda = r.
void HeadNetFitter::apply_pulls(const std::vector<NetPull>& pulls, const Vec3d& pole, Eigen::MatrixXd& y) const {
    const long k = long(pulls.size());
    if (k == 0) return;
    std::vector<Basis> basis;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(unknowns_, k);
    for (long c = 0; c < k; ++c) {
        basis.push_back(basis_at(pulls[size_t(c)].uw));
        for (const auto& [p, w] : basis.back().unknowns) a(p, c) += w;
    }
    const Eigen::MatrixXd ar = reduce_.transpose() * a;
    const Eigen::MatrixXd z = solver_.solve(ar);
    const Eigen::MatrixXd az = ar.transpose() * z;
    const Eigen::MatrixXd x = full(y, pole);
    Eigen::MatrixXd g(k, k);
    Eigen::VectorXd r(k);
    for (long c = 0; c < k; ++c) {
        const NetPull& pc = pulls[size_t(c)];
        for (long d = 0; d < k; ++d) g(c, d) = az(c, d) * pc.normal.dot(pulls[size_t(d)].normal);
        g(c, c) += 1.0 / pull_weight_;
        Vec3d at = pole * basis[size_t(c)].pole;
        for (const auto& [p, w] : basis[size_t(c)].unknowns) at += Vec3d(x(p, 0), x(p, 1), x(p, 2)) * w;
        r[c] = pc.normal.dot(at) - pc.offset;
    }
    const Eigen::VectorXd lambda = g.ldlt().solve(r);
    for (long c = 0; c < k; ++c) {
        const Vec3d& n = pulls[size_t(c)].normal;
        for (int axis = 0; axis < 3; ++axis) y.col(axis) -= (lambda[c] * n[axis]) * z.col(c);
    }
}

SplineSurface HeadNetFitter::fit(const std::vector<Vec3d>& vertices, const Vec3d& pole,
                                 const std::vector<Vec3d>& landmark_targets, const std::vector<NetPull>& pulls) const {
    if (landmark_targets.size() != landmark_names_.size())
        throw RenderError("the head net needs a target for each of its " + std::to_string(landmark_names_.size()) + " landmarks");
    SplineSurface out = grid_;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(unknowns_, 3);
    for (const Row& r : rows_) {
        const Vec3d target = r.vertex >= 0 ? vertices[size_t(r.vertex)] : landmark_targets[size_t(-1 - r.vertex)];
        const Vec3d t = target * r.root_weight - pole * r.pole;
        for (const auto& [p, wp] : r.unknowns) {
            rhs(p, 0) += wp * t.x;
            rhs(p, 1) += wp * t.y;
            rhs(p, 2) += wp * t.z;
        }
    }
    rhs -= pole_column_ * Eigen::RowVector3d(pole.x, pole.y, pole.z);
    Eigen::MatrixXd y = solver_.solve(Eigen::MatrixXd(reduce_.transpose() * rhs));
    apply_pulls(pulls, pole, y);
    const Eigen::MatrixXd x = full(y, pole);
    const int nu = out.nu();
    for (int i = 0; i < nu; ++i) out.control(i, 0) = pole;
    for (int j = 1; j < out.nw(); ++j)
        for (int i = 0; i < nu; ++i) {
            const long k = i + nu * (j - 1);
            out.control(i, j) = Vec3d(x(k, 0), x(k, 1), x(k, 2));
        }
    return out;
}

std::vector<NetPull> outline_pulls(const HeadModel& model, const FittedHead& fit) {
    std::vector<NetPull> out;
    for (const OutlineContact& c : fit.outline_contacts)
        out.push_back({model.chart[size_t(c.vertex)], c.normal, c.offset});
    return out;
}

namespace {

// The fitter's net through `vertices`, its landmarks at `target(name)` and the pole at `pole`,
// pulled by `pulls`, with the neck's tube below the ring through the targets' neck points.
template <class Target>
SplineSurface net_with_neck(const HeadModel& model, const std::vector<Vec3d>& vertices, const Vec3d& pole,
                            const Target& target, const std::vector<NetPull>& pulls) {
    std::vector<Vec3d> targets;
    for (const std::string& name : model.net_fitter->landmarks()) targets.push_back(target(name));
    const NeckRing ring = neck_ring(target("nk_f"), target("nk_b"), target("nk_l"), target("nk_r"));
    return with_closed_neck(model.net_fitter->fit(vertices, pole, targets, pulls), ring, face_layout().node.at("nk_f").y);
}

}  // namespace

SplineSurface fitted_head_net(const HeadModel& model, const FittedHead& fit, const std::vector<FeaturePoint>& points) {
    if (!model.net_fitter) throw RenderError("the head model was loaded without its chart");
    const Eigen::VectorXd shape = model.shape(fit.identity, fit.expression);
    Vec3d pole = fit.to_world(model.landmark(shape, "v"));  // unless "v" is given
    for (const FeaturePoint& p : points)
        if (p.name == "v" && p.known == kKnownAll) pole = p.position;
    auto target = [&](const std::string& name) {
        Vec3d t = fit.to_world(model.landmark(shape, name));
        // The mouth's corners stay where the fitted head has them: the lips curl tightly there,
        // and a row pulling the net toward a photographed corner the head misses (the demo face's
        // by about 0.6 cm, the test heads' alike) pinches a fold into it, a dark slit in a
        // three-quarter view. Their residuals go to the smoothing levels (face_surface's
        // head_shape), whose wider reach spreads them over the lips and cheek.
        if (name == "ch_l" || name == "ch_r") return t;
        for (const FeaturePoint& p : points)
            if (p.name == name)
                for (int a = 0; a < 3; ++a)
                    if (p.known & (1u << a)) t[a] = p.position[a];
        return t;
    };
    return net_with_neck(model, fit.vertices, pole, target, outline_pulls(model, fit));
}

SplineSurface model_shape_net(const HeadModel& model, const Eigen::VectorXd& shape) {
    if (!model.net_fitter) throw RenderError("the head model was loaded without its chart");
    std::vector<Vec3d> vertices(size_t(model.vertex_count));
    for (int v = 0; v < model.vertex_count; ++v) vertices[size_t(v)] = model.vertex(shape, v);
    auto target = [&](const std::string& name) { return model.landmark(shape, name); };
    return net_with_neck(model, vertices, model.landmark(shape, "v"), target, {});
}

}  // namespace kao
