// The fitted head as the global shape [S4.3 extended; docs/ARCHITECTURE.md]: the net of the model's own neutral head lies
// on its charted vertices; a pull draws it onto a plane; a build on a head net still passes through every feature point, and a
// moved point changes only the patches near it (the head net fixed per face, not refitted).
#include "face/face_layout.h"
#include "face/face_surface.h"
#include "face/head_net.h"
#include "face/landmarks.h"
#include "io/head_model_file.h"
#include "support/model_points.h"
#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>

namespace kao {
namespace {

const HeadModel& model() { return *shared_head_model(); }

// The model's neutral head as a fit's input: its vertices, its landmarks' targets (in the order
// the model's fitter wants them) and its pole.
struct NeutralHead {
    std::vector<Vec3d> vertices, targets;
    Vec3d pole;
};
NeutralHead neutral_head(const HeadModel& m) {
    NeutralHead h;
    for (int v = 0; v < m.vertex_count; ++v) h.vertices.push_back(m.vertex(m.neutral, v));
    for (const std::string& name : m.net_fitter->landmarks()) h.targets.push_back(m.landmark(m.neutral, name));
    h.pole = m.landmark(m.neutral, "v");
    return h;
}

// The net of the neutral head lies on its charted vertices: within 0.25 cm on average with the
// build's bending term, closer with the light one the chart's rounds use (tools/make-head-chart).
TEST(HeadNet, TheNeutralHeadsNetLiesOnItsVertices) {
    const HeadModel& m = model();
    std::vector<Vec3d> vertices(size_t(m.vertex_count));
    for (int v = 0; v < m.vertex_count; ++v) vertices[size_t(v)] = m.vertex(m.neutral, v);
    auto mean_distance = [&](const HeadNetFitter& fitter) {
        std::vector<Vec3d> targets;
        for (const std::string& name : fitter.landmarks()) targets.push_back(m.landmark(m.neutral, name));
        const SplineSurface net = fitter.fit(vertices, m.landmark(m.neutral, "v"), targets);
        EXPECT_EQ(net.control(3, 0), m.landmark(m.neutral, "v"));  // the pole
        double sum = 0;
        int n = 0;
        for (int v = 0; v < m.vertex_count; ++v) {
            if (!m.charted[size_t(v)]) continue;
            sum += (net.evaluate(m.chart[size_t(v)].x, m.chart[size_t(v)].y) - vertices[size_t(v)]).length();
            ++n;
        }
        return sum / n;
    };
    const double built = mean_distance(*m.net_fitter), light = mean_distance(HeadNetFitter(m.chart, m.charted, 0.02));
    EXPECT_LT(built, 0.25);  // cm, on a head about 25 cm tall
    EXPECT_LT(light, 0.05);
    EXPECT_LT(light, built);
}

// The crown's pole is G1 [issue 27]: the net's first row lies in one plane through the pole, so
// the surface has one tangent plane there; fitted freely, the row bent the crown into a cone whose
// point and ridges showed in every view from above. The surface's normals just off the pole then
// agree all around it.
TEST(HeadNet, TheCrownsFirstRowLiesInOnePlaneThroughThePole) {
    const NeutralHead h = neutral_head(model());
    const Vec3d& pole = h.pole;
    const SplineSurface net = model().net_fitter->fit(h.vertices, pole, h.targets);
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    double reach = 0;
    for (int i = 0; i < net.nu(); ++i) {
        const Vec3d d = net.control(i, 1) - pole;
        const Eigen::Vector3d e(d.x, d.y, d.z);
        scatter += e * e.transpose();
        reach = std::max(reach, d.length());
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
    const Eigen::Vector3d n = eig.eigenvectors().col(0);  // the least spread: the plane's normal
    double off = 0;
    for (int i = 0; i < net.nu(); ++i) {
        const Vec3d d = net.control(i, 1) - pole;
        off = std::max(off, std::abs(n.dot(Eigen::Vector3d(d.x, d.y, d.z))));
    }
    EXPECT_GT(reach, 0.1);              // cm: a ring, not a point
    EXPECT_LT(off, 1e-9 * reach);       // in one plane through the pole
    EXPECT_GT(std::abs(n.y()), 0.7);    // the crown's plane, facing up
    // Just off the pole, the normals all around agree (they fanned out over a cone before).
    auto normal = [&](double u, double w) {
        const double h = 1e-6;
        const Vec3d du = net.evaluate(std::fmod(u + h, 1.0), w) - net.evaluate(u, w);
        const Vec3d dw = net.evaluate(u, w + h) - net.evaluate(u, w);
        return du.cross(dw).normalized();
    };
    const double w = 0.25 * net.w().greville(1);
    const Vec3d first = normal(0.0, w);
    for (int k = 1; k < 16; ++k) EXPECT_GT(normal(k / 16.0, w).dot(first), std::cos(radians(10.0))) << "u " << k / 16.0;
}

// A pull draws the net onto its plane (the Woodbury update solves the system with the pull's row
// added): a point pulled 1 cm outward comes most of the way there, and the far side of the head
// stays where it was.
TEST(HeadNet, APullDrawsTheNetOntoItsPlane) {
    const HeadModel& m = model();
    const NeutralHead h = neutral_head(m);
    const std::vector<Vec3d>&vertices = h.vertices, &targets = h.targets;
    const Vec3d& pole = h.pole;
    const SplineSurface plain = m.net_fitter->fit(vertices, pole, targets);
    const Vec2d uw = face_layout().node.at("zy_l") + Vec2d(0.0, 0.03), far = face_layout().node.at("zy_r");
    const Vec3d at = plain.evaluate(uw.x, uw.y), normal = Vec3d(1, 0, 0);
    const SplineSurface pulled = m.net_fitter->fit(vertices, pole, targets, {{uw, normal, normal.dot(at) + 1.0}});
    const double moved = normal.dot(pulled.evaluate(uw.x, uw.y) - at);
    EXPECT_GT(moved, 0.5);
    EXPECT_LT(moved, 1.0);
    EXPECT_LT((pulled.evaluate(far.x, far.y) - plain.evaluate(far.x, far.y)).length(), 0.01);
    EXPECT_EQ(pulled.control(3, 0), pole);
}

// The same locality as the analytic build's (tests/face/face_surface_test.cpp), on a head net.
TEST(HeadNet, ABuildOnTheHeadNetPassesThroughEveryPointAndStaysLocal) {
    FaceBuildInput in(test::model_neutral_points());
    in.head = fit_face_head(model(), in.points, FaceParameters{});
    const FaceSurface base = build_face_surface(in);
    for (const FeatureFit& f : base.fits) EXPECT_LE(f.residual, 1e-9) << f.name;
    // Patches whose w span lies inside [w0, w1].
    auto between = [&](double w0, double w1) {
        std::vector<size_t> out;
        const auto& bw = base.fine_photographed.w().breaks();
        const size_t su = size_t(base.fine_photographed.u().spans());
        for (size_t kw = 0; kw + 1 < bw.size(); ++kw)
            if (bw[kw] >= w0 && bw[kw + 1] <= w1)
                for (size_t ku = 0; ku < su; ++ku) out.push_back(ku + su * kw);
        return out;
    };
    auto moved = [&](const std::string& name, const Vec3d& d) {
        FaceBuildInput m = in;  // the same head net: no refit
        for (FeaturePoint& p : m.points)
            if (p.name == name) p.position += d;
        const FaceSurface f = build_face_surface(m);
        for (const FeatureFit& fit : f.fits) EXPECT_LE(fit.residual, 1e-9) << fit.name;
        return f.fine_photographed.patches();
    };
    const std::vector<BiquarticPatch> before = base.fine_photographed.patches();
    const std::vector<BiquarticPatch> chin = moved("gn", Vec3d(0.3, -0.4, 0.6)), eye = moved("ex_l", Vec3d(-0.2, 0.15, -0.3));
    size_t changed = 0;
    for (size_t k = 0; k < before.size(); ++k) changed += before[k].net() != chin[k].net();
    EXPECT_GT(changed, 0u);
    const FaceLayout& l = face_layout();
    for (size_t k : between(0.0, l.node.at("g").y)) EXPECT_EQ(before[k].net(), chin[k].net()) << "forehead patch " << k;
    for (size_t k : between(l.node.at("gn").y, 1.0)) EXPECT_EQ(before[k].net(), eye[k].net()) << "chin patch " << k;
}

}  // namespace
}  // namespace kao
