// The fitted head's insides [S4.5, S4.6]: eyeball spheres through its lid margins and the dental
// arch along its lips' inner line, from the identity alone (closed eyes or a parted mouth in the
// fit do not move them) and moved with the feature points' misfit round each opening.
#include "face/head_interior.h"
#include "io/head_model_file.h"
#include "support/model_points.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

const HeadModel& model() { return *shared_head_model(); }

// The neutral head as its own fit: the similarity the identity, no modes, no expressions.
FittedHead neutral_fit() {
    FittedHead f;
    f.expression = Eigen::VectorXd::Zero(long(model().expression_names.size()));
    return f;
}

TEST(HeadInterior, ASphereThroughARingOfItsPointsIsFound) {
    const Vec3d c(0.3, -0.2, 1.0);
    const double r = 1.5;
    std::vector<Vec3d> ring;  // a wavy ring on the sphere's front, as lid margins are
    for (int k = 0; k < 24; ++k) {
        const double a = 2 * kPi * k / 24, lat = 0.35 + 0.15 * std::cos(3 * a);
        ring.push_back(c + Vec3d(std::sin(lat) * std::cos(a), std::sin(lat) * std::sin(a), std::cos(lat)) * r);
    }
    const EyeSphere s = sphere_through_ring(ring, r);
    EXPECT_LT((s.center - c).length(), 1e-9);
    EXPECT_EQ(s.radius, r);
}

TEST(HeadInterior, TheNeutralHeadsEyeballsRestUnderItsLidsAndItsTeethBehindItsLips) {
    const HeadModel& m = model();
    const FaceParameters params;
    const HeadInterior in = head_interior(m, neutral_fit(), test::model_neutral_points(), params);
    for (int k = 0; k < 2; ++k) {
        const EyeSphere& e = in.eyes[k];
        const std::string side = k == 0 ? "l" : "r";
        EXPECT_EQ(e.radius, params.eyes.model_radius_cm);
        const Vec3d corners = (m.landmark(m.neutral, "en_" + side) + m.landmark(m.neutral, "ex_" + side)) * 0.5;
        EXPECT_GT(corners.z - e.center.z, 0.3);  // cm behind the corners, inside the head
        EXPECT_LT(corners.z - e.center.z, 1.0);
        EXPECT_LT(std::abs(corners.x - e.center.x), 0.3);
        for (int v : m.openings.eye[k])  // every lid-margin vertex within 1.5 mm of the eyeball
            EXPECT_LT(std::abs((m.vertex(m.neutral, v) - e.center).length() - e.radius), 0.15) << side << " " << v;
    }
    const DentalArch& a = in.dental_arch;
    const Vec3d sto = m.landmark(m.neutral, "sto");
    EXPECT_NEAR(a.width, (m.landmark(m.neutral, "ch_l") - m.landmark(m.neutral, "ch_r")).length(), 1e-12);
    EXPECT_NEAR(a.upper.front.x, 0.0, 1e-6);
    EXPECT_GT(sto.z - a.upper.front.z, 0.3);  // behind the lips
    EXPECT_LT(sto.z - a.upper.front.z, 1.0);
    // An overbite: the lower incisors' edge behind the upper ones and above their edge.
    EXPECT_LT(a.lower.front.z, a.upper.front.z);
    EXPECT_GT(a.lower.front.y, a.upper.front.y);
    EXPECT_NEAR(a.upper.depth(), params.teeth.arch_depth * a.width, 1e-9);
    // Flatter at the front than a parabola to the molars: the lips' curve, then back.
    const double parabola = a.upper.depth() / (a.upper.half_width * a.upper.half_width);
    EXPECT_GT(a.upper.curvature, 0.0);
    EXPECT_LT(a.upper.curvature, parabola);
}

TEST(HeadInterior, ClosedEyesAndAnOpenMouthInTheFitDoNotMoveThem) {
    const HeadModel& m = model();
    FittedHead closed = neutral_fit();
    for (const char* name : {"eyeBlink_L", "eyeBlink_R", "jawOpen"}) closed.expression[m.expression_index(name)] = 1.0;
    // The points as photographed with that expression: the head's own landmarks then.
    std::vector<FeaturePoint> points = test::model_neutral_points();
    const Eigen::VectorXd shape = m.shape(closed.identity, closed.expression);
    for (FeaturePoint& p : points) p.position = m.landmark(shape, p.name);
    const HeadInterior a = head_interior(m, neutral_fit(), test::model_neutral_points(), {});
    const HeadInterior b = head_interior(m, closed, points, {});
    for (int k = 0; k < 2; ++k) EXPECT_LT((a.eyes[k].center - b.eyes[k].center).length(), 1e-9);
    EXPECT_LT((a.dental_arch.upper.front - b.dental_arch.upper.front).length(), 1e-9);
}

TEST(HeadInterior, TheyFollowTheFeaturePointsMisfitRoundEachOpening) {
    const HeadModel& m = model();
    std::vector<FeaturePoint> points = test::model_neutral_points();
    const Vec3d eye_shift(0.1, 0.05, -0.02), mouth_shift(-0.03, 0.02, 0.08);
    for (FeaturePoint& p : points) {
        if (p.name == "en_l" || p.name == "ex_l") p.position += eye_shift;
        if (p.name == "ch_l" || p.name == "ch_r" || p.name == "sto") p.position += mouth_shift;
    }
    const HeadInterior a = head_interior(m, neutral_fit(), test::model_neutral_points(), {});
    const HeadInterior b = head_interior(m, neutral_fit(), points, {});
    EXPECT_LT((b.eyes[0].center - a.eyes[0].center - eye_shift).length(), 1e-9);
    EXPECT_LT((b.eyes[1].center - a.eyes[1].center).length(), 1e-12);  // the other eye stays
    EXPECT_LT((b.dental_arch.upper.front - a.dental_arch.upper.front - mouth_shift).length(), 1e-9);
    EXPECT_LT((b.dental_arch.lower.front - a.dental_arch.lower.front - mouth_shift).length(), 1e-9);
}

}  // namespace
}  // namespace kao
