// The head-model fit [S4.3 extended]: a head made from the model itself (known identity,
// expression and similarity) is recovered from its landmarks; one-photo points' unknown axes do
// not pull; the fit is deterministic; swapped points give a warning naming them; the outline
// samples' normals are the edge's.
#include "face/head_fit.h"
#include "face/head_outline.h"
#include "face/landmarks.h"
#include "io/head_model_file.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

const HeadModel& model() { return *shared_head_model(); }

struct TrueHead {
    FittedHead pose;                   // the similarity and coefficients the points were made with
    std::vector<FeaturePoint> points;  // every landmark, every axis known
    Eigen::VectorXd shape;
};

TrueHead true_head() {
    const HeadModel& m = model();
    TrueHead t;
    t.pose.scale = 0.2;
    t.pose.rotation = Eigen::AngleAxisd(0.08, Eigen::Vector3d::UnitY()).toRotationMatrix();
    t.pose.translation = Vec3d(0.1, 1.5, 0.3);
    Eigen::VectorXd c = Eigen::VectorXd::Zero(20), e = Eigen::VectorXd::Zero(m.expression.cols());
    for (int i = 0; i < 20; ++i) c[i] = (i % 2 ? -0.9 : 1.1) / (1 + 0.1 * i);
    e[m.expression_index("eyeBlink_L")] = 0.7;
    t.shape = m.shape(c, e);
    for (const Landmark& l : landmark_table())
        t.points.push_back({l.name, t.pose.to_world(m.landmark(t.shape, l.name)), kKnownAll, 0, false});
    return t;
}

double mean_vertex_error(const std::vector<Vec3d>& a, const TrueHead& t) {
    const HeadModel& m = model();
    double sum = 0;
    for (int v = 0; v < m.vertex_count; ++v) sum += (a[size_t(v)] - t.pose.to_world(m.vertex(t.shape, v))).length();
    return sum / m.vertex_count;
}

TEST(HeadFit, RecoversAHeadOfTheModelFromItsLandmarks) {
    const TrueHead t = true_head();
    const FittedHead f = fit_head(model(), t.points);
    // Size is shared between the scale and the first identity modes: a few percent either way.
    EXPECT_NEAR(f.scale, t.pose.scale, 0.08 * t.pose.scale);
    EXPECT_LT((f.rotation - t.pose.rotation).norm(), 0.03);
    // The fitted head is much closer to the truth than the mean head under the true similarity.
    std::vector<Vec3d> mean(size_t(model().vertex_count));
    for (int v = 0; v < model().vertex_count; ++v) mean[size_t(v)] = t.pose.to_world(model().vertex(model().neutral, v));
    const double fitted = mean_vertex_error(f.vertices, t), unfitted = mean_vertex_error(mean, t);
    EXPECT_LT(fitted, 0.4 * unfitted) << fitted << " vs " << unfitted;
    // The closed left eye is seen as a blink of that eye.
    EXPECT_GT(f.expression[model().expression_index("eyeBlink_L")], 0.3);
    EXPECT_LT(f.expression[model().expression_index("eyeBlink_R")], 0.2);
    EXPECT_TRUE(f.warnings.empty());
}

TEST(HeadFit, UnknownAxesOfOnePhotoPointsDoNotPull) {
    TrueHead t = true_head();
    for (FeaturePoint& p : t.points)
        if (p.name == "al_l" || p.name == "en_r" || p.name == "zy_l") p.known = kKnownX | kKnownY;
    const FittedHead a = fit_head(model(), t.points);
    for (FeaturePoint& p : t.points)
        if (p.known != kKnownAll) p.position.z += 100;
    const FittedHead b = fit_head(model(), t.points);
    EXPECT_EQ(a.vertices, b.vertices);
}

TEST(HeadFit, IsDeterministic) {
    const TrueHead t = true_head();
    EXPECT_EQ(fit_head(model(), t.points).vertices, fit_head(model(), t.points).vertices);
}

// Two points swapped (the left eye's outer corner entered at the mouth's corner and back).
TEST(HeadFit, SwappedPointsWarnNamingThem) {
    TrueHead t = true_head();
    FeaturePoint *ex = nullptr, *ch = nullptr;
    for (FeaturePoint& p : t.points) {
        if (p.name == "ex_l") ex = &p;
        if (p.name == "ch_l") ch = &p;
    }
    std::swap(ex->position, ch->position);
    const FittedHead f = fit_head(model(), t.points);
    ASSERT_EQ(f.warnings.size(), 1u);
    EXPECT_NE(f.warnings[0].find("ex_l"), std::string::npos) << f.warnings[0];
    EXPECT_NE(f.warnings[0].find("ch_l"), std::string::npos) << f.warnings[0];
    EXPECT_TRUE(fit_head(model(), true_head().points).warnings.empty());
}

// A disc's silhouette on both photos (radius 100 px about the origin, one world unit a pixel):
// every sample's normal is the disc's outward radius at its edge point, within the chord's error,
// so near the top it points up rather than sideways.
TEST(HeadOutline, EachSamplesNormalIsTheEdgesOutwardNormal) {
    PhotoSilhouette disc;
    for (int r = 0; r < 240; ++r) {
        const double y = 120 - (r + 0.5), half = 10000 - y * y;
        disc.first.push_back(half > 0 ? std::floor(120 - std::sqrt(half)) : -1);
        disc.last.push_back(half > 0 ? std::ceil(120 + std::sqrt(half)) - 1 : -1);
    }
    PhotoMapping m;
    m.front_cx = m.front_cy = m.side_cz = 120;
    const std::vector<OutlineSample> samples = outline_samples(disc, disc, m, 10);
    ASSERT_GT(samples.size(), 60u);
    double top_up = 0;
    for (const OutlineSample& s : samples) {
        const double radial_a = s.value / std::hypot(s.value, s.y), radial_y = s.y / std::hypot(s.value, s.y);
        EXPECT_NEAR(std::hypot(s.normal_axis, s.normal_y), 1.0, 1e-12);
        EXPECT_GT(s.normal_axis * radial_a + s.normal_y * radial_y, 0.97) << s.axis << " " << s.y << " " << s.value;
        top_up = std::max(top_up, s.normal_y);
    }
    EXPECT_GT(top_up, 0.8);
}

}  // namespace
}  // namespace kao
