// The expression truth bench (tools/bench --expression-truth, tools/src/expression_truth.h): its
// comparison of kao's motion with the model's (motion_truth.h), and the whole pipeline on one
// seeded identity with two expressions through kao_bench.
#include "motion_truth.h"
#include "io/head_model_file.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <cmath>
#include <string>
#include <vector>

namespace {

using kao::Vec3d;

// A small motion: one vertex moving 2 cm, one 1 cm, one 0.1 cm (below a tenth of the largest),
// one still.
const std::vector<Vec3d> kModel = {Vec3d(0, 2, 0), Vec3d(1, 0, 0), Vec3d(0, 0, 0.1), Vec3d(0, 0, 0)};

TEST(ExpressionTruth, TheModelsOwnMotionHasNoError) {
    const kao::MotionFigures f = kao::compare_motion(kModel, kModel);
    EXPECT_DOUBLE_EQ(f.largest, 2.0);
    EXPECT_EQ(f.mean_error, 0.0);
    EXPECT_EQ(f.mean_error_over_largest, 0.0);
    EXPECT_EQ(f.moving_mean_error_over_largest, 0.0);
    EXPECT_EQ(f.moving, 2u);
}

TEST(ExpressionTruth, AFaceThatDoesNotMoveErrsByTheModelsWholeMotion) {
    const kao::MotionFigures f = kao::compare_motion(std::vector<Vec3d>(4, Vec3d(0.0)), kModel);
    EXPECT_DOUBLE_EQ(f.mean_error, 3.1 / 4);
    EXPECT_DOUBLE_EQ(f.mean_error_over_largest, 3.1 / 4 / 2);
    EXPECT_DOUBLE_EQ(f.still_mean_over_largest, f.mean_error_over_largest);
    EXPECT_DOUBLE_EQ(f.moving_mean_error_over_largest, 1.5 / 2);  // the 2 and 1 cm vertices
    EXPECT_DOUBLE_EQ(f.still_moving_mean_over_largest, f.moving_mean_error_over_largest);
}

TEST(ExpressionTruth, AMotionTheOtherWayErrsByTwiceIt) {
    std::vector<Vec3d> reversed;
    for (const Vec3d& d : kModel) reversed.push_back(-d);
    EXPECT_DOUBLE_EQ(kao::compare_motion(reversed, kModel).mean_error_over_largest, 2 * 3.1 / 4 / 2);
}

TEST(ExpressionTruth, MismatchedMotionsAreRefused) {
    EXPECT_THROW(kao::compare_motion({Vec3d(0.0)}, kModel), std::invalid_argument);
    EXPECT_THROW(kao::compare_motion({}, {}), std::invalid_argument);
}

TEST(ExpressionTruth, TheFaceIsTheFrontBetweenTheHairlineAndTheChin) {
    EXPECT_TRUE(kao::in_truth_face({0.5, 0.4}));
    EXPECT_FALSE(kao::in_truth_face({0.5, 0.05}));   // the scalp above the hairline
    EXPECT_FALSE(kao::in_truth_face({0.5, 0.8}));    // the neck
    EXPECT_FALSE(kao::in_truth_face({0.75, 0.4}));   // the side of the head at the ear
    EXPECT_FALSE(kao::in_truth_face({0.0, 0.4}));    // the back
}

// The model's vertex nearest a landmark of its neutral head.
int nearest_vertex(const kao::HeadModel& m, const std::string& landmark) {
    const Vec3d p = m.landmark(m.neutral, landmark);
    int best = 0;
    for (int v = 1; v < m.vertex_count; ++v)
        if ((m.vertex(m.neutral, v) - p).length() < (m.vertex(m.neutral, best) - p).length()) best = v;
    return best;
}

TEST(ExpressionTruth, TheLipsAndLidsMarginsAreTheirOwnByTheMeshsTopology) {
    const auto m = kao::shared_head_model();
    const std::vector<int> mouth = kao::margin_sides(*m, m->openings.mouth);
    EXPECT_EQ(mouth[size_t(nearest_vertex(*m, "ls"))], 0);  // the upper lip
    EXPECT_EQ(mouth[size_t(nearest_vertex(*m, "li"))], 1);  // the lower lip
    const std::vector<int> eye = kao::margin_sides(*m, m->openings.eye[0]);
    EXPECT_EQ(eye[size_t(nearest_vertex(*m, "ps_l"))], 0);
    EXPECT_EQ(eye[size_t(nearest_vertex(*m, "pi_l"))], 1);
    // Each lip's own boundary vertices (the loop less its corners) are at 0 edges from their arc.
    size_t upper = 0, lower = 0;
    for (int v : m->openings.mouth) (mouth[size_t(v)] == 0 ? upper : lower) += mouth[size_t(v)] >= 0;
    EXPECT_GT(upper, 10u);
    EXPECT_GT(lower, 10u);
}

// One identity of seed 7, jawOpen and mouthSmileLeft: the document's fields are there and
// finite, and kao's motion beats standing still (the error is below the model's own mean motion).
TEST(ExpressionTruth, OneHeadTwoExpressionsThroughTheBench) {
    const auto dir = kao::test::fresh_folder("expression_truth");
    const std::string library = std::string(KAO_SOURCE_DIR) + "/scenes/expressions/arkit";
    const auto run = kao::test::run_tool(KAO_BENCH_BINARY,
                                         "--expression-truth --seed 7 --heads 1 --expressions jawOpen,mouthSmileLeft "
                                         "--library " + library + " --keep " + (dir / "photos").string(), dir);
    ASSERT_EQ(run.code, 0) << run.err;
    const nlohmann::json j = nlohmann::json::parse(run.out).at("expression_truth");
    EXPECT_EQ(j.at("seed"), 7);
    EXPECT_EQ(j.at("heads"), 1);
    ASSERT_EQ(j.at("per_expression").size(), 2u);
    ASSERT_EQ(j.at("per_head").size(), 1u);
    EXPECT_GT(j.at("face_vertices").get<int>(), 1000);
    for (const auto& e : j.at("per_expression")) {
        for (const char* k : {"largest_cm", "mean_error_cm", "mean_error_over_largest", "moving_mean_error_over_largest"})
            EXPECT_TRUE(std::isfinite(e.at(k).get<double>())) << e.at("name") << " " << k;
        EXPECT_GT(e.at("largest_cm").get<double>(), 0.3) << e.at("name");  // both move the skin by cm
        EXPECT_LT(e.at("mean_error_over_largest").get<double>(), e.at("still_mean_over_largest").get<double>())
            << e.at("name");
        EXPECT_LT(e.at("moving_mean_error_over_largest").get<double>(),
                  e.at("still_moving_mean_over_largest").get<double>()) << e.at("name");
    }
    EXPECT_TRUE(std::isfinite(j.at("worst_mean_error_over_largest").get<double>()));
    EXPECT_GT(j.at("per_head")[0].at("seam_side_corrections").get<int>(), 0);  // the lips' contact surfaces
    EXPECT_EQ(j.at("expressions_within_target").get<int>(), 2);
    EXPECT_TRUE(std::filesystem::exists(dir / "photos" / "identity-0" / "front.png"));  // --keep keeps them
    const double width = j.at("per_head")[0].at("face_width_cm").get<double>();
    EXPECT_GT(width, 10.0);  // a human face in the model's centimetres
    EXPECT_LT(width, 20.0);
}

// The bench's target on three seeded heads, for every expression of the library: the mean error
// within a tenth of the expression's largest displacement, and within a fifth over the vertices
// that move (the ones a viewer sees move).
TEST(ExpressionTruth, EveryExpressionIsWithinTheTargetOnThreeHeads) {
    const auto dir = kao::test::fresh_folder("expression_truth_all");
    const std::string library = std::string(KAO_SOURCE_DIR) + "/scenes/expressions/arkit";
    const auto run = kao::test::run_tool(KAO_BENCH_BINARY, "--expression-truth --seed 1 --heads 3 --library " + library, dir);
    ASSERT_EQ(run.code, 0) << run.err;
    const nlohmann::json j = nlohmann::json::parse(run.out).at("expression_truth");
    ASSERT_EQ(j.at("heads"), 3);
    const nlohmann::json& all = j.at("per_expression");
    EXPECT_EQ(all.size(), 51u);  // the ARKit set but tongueOut, which the model does not have
    for (const auto& e : all) {
        EXPECT_LE(e.at("mean_error_over_largest").get<double>(), 0.10) << e.at("name");
        EXPECT_LE(e.at("moving_mean_error_over_largest").get<double>(), 0.20) << e.at("name");
    }
    EXPECT_EQ(j.at("expressions_within_target").get<size_t>(), all.size());
}

TEST(ExpressionTruth, AnExpressionTheLibraryDoesNotHaveIsBadInput) {
    const auto dir = kao::test::fresh_folder("expression_truth_bad");
    const std::string library = std::string(KAO_SOURCE_DIR) + "/scenes/expressions/arkit";
    const auto run = kao::test::run_tool(KAO_BENCH_BINARY,
                                         "--expression-truth --heads 1 --expressions jawOpen,jawOpne --library " + library, dir);
    EXPECT_EQ(run.code, 2);
    EXPECT_NE(run.err.find(library), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("jawOpne"), std::string::npos) << run.err;
    EXPECT_TRUE(run.out.empty());
}

}  // namespace
