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

// Control rows [i, j, alpha, beta, gamma] (what kao writes) and the object form both read; a
// short row or a row on the crown's pole is exit 2 naming its place.
TEST(ExpressionFile, ControlRowsAndTheirMistakes) {
    const test::ScratchDir dir("kao_expression_rows");
    const std::string path = (dir / "e.json").string();
    std::ofstream(path) << R"({"kao_expression": 1, "name": "x", "controls": [[5, 6, 0.5, -0.25, 1],
        {"control": [7, 8], "alpha": 1, "beta": 2, "gamma": 3}]})";
    const Expression e = load_expression_file(path);
    EXPECT_EQ(e.controls.at({5, 6}), Vec3d(0.5, -0.25, 1));
    EXPECT_EQ(e.controls.at({7, 8}), Vec3d(1, 2, 3));
    for (const auto& [text, pointer] : std::vector<std::pair<std::string, std::string>>{
             {R"([[5, 6, 0.5, 1]])", "/controls/0"}, {R"([[1, 2, 3, 4, 5], [5, 0, 0.5, 1, 2]])", "/controls/1/1"},
             {R"([[5, 6, "a", 1, 2]])", "/controls/0/2"}, {R"([[156, 6, 0.5, 1, 2]])", "/controls/0/0"},
             {R"([[5, 131, 0.5, 1, 2]])", "/controls/0/1"}}) {  // the fine grid is 156 x 131
        std::ofstream(path) << R"({"kao_expression": 1, "name": "x", "controls": )" + text + "}";
        try {
            load_expression_file(path);
            ADD_FAILURE() << "no error for " << text;
        } catch (const InputError& err) {
            EXPECT_NE(std::string(err.what()).find(pointer), std::string::npos) << text << ": " << err.what();
            EXPECT_NE(std::string(err.what()).find(path), std::string::npos) << err.what();
        }
    }
}

}  // namespace
}  // namespace kao
