// Expression files: what expression_json writes reads back the same (points, controls, angles); posed files
// give their control targets; a bad control index names its place.
#include "base/error.h"
#include "io/expression_file.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <fstream>

namespace kao {
namespace {

TEST(ExpressionFile, WrittenReadsBackTheSame) {
    const test::ScratchDir dir("kao_expr_file");
    Expression e;
    e.name = "test";
    e.pose.jaw_deg = 7.5;
    e.pose.upper_lid_deg[1] = -12;
    e.pose.eye_pitch_deg[0] = 3;
    e.points["ch_l"] = {Vec3d(0.1, -0.2, 0.003), false, true};
    e.controls[{12, 34}] = Vec3d(-0.5, 0.25, 0.125);
    const std::string path = (dir / "e.json").string();
    std::ofstream(path) << expression_json(e).dump();
    const Expression r = load_expression_file(path);
    EXPECT_EQ(r.name, "test");
    EXPECT_EQ(r.pose.jaw_deg, 7.5);
    EXPECT_EQ(r.pose.upper_lid_deg[1], -12);
    EXPECT_EQ(r.pose.eye_pitch_deg[0], 3);
    EXPECT_EQ(r.points.at("ch_l").abc, Vec3d(0.1, -0.2, 0.003));
    EXPECT_FALSE(r.points.at("ch_l").forward_u);
    EXPECT_TRUE(r.points.at("ch_l").forward_w);
    EXPECT_EQ(r.controls.at({12, 34}), Vec3d(-0.5, 0.25, 0.125));
}

TEST(ExpressionFile, PosedControlsAndTheirMistakes) {
    const test::ScratchDir dir("kao_posed_file");
    const std::string path = (dir / "p.json").string();
    std::ofstream(path) << R"({"kao_posed": 1, "controls": [{"control": [3, 4], "position": [1, 2, 3]}]})";
    EXPECT_EQ(load_posed_file(path).controls.at({3, 4}), Vec3d(1, 2, 3));
    std::ofstream(path) << R"({"kao_posed": 1, "controls": [{"control": [3, 0], "position": [1, 2, 3]}]})";
    try {
        load_posed_file(path);
        FAIL() << "no error";
    } catch (const InputError& err) {
        EXPECT_NE(std::string(err.what()).find("/controls/0/control/1"), std::string::npos) << err.what();
    }
}

}  // namespace
}  // namespace kao
