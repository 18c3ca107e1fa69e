// `kao expression encode` and `apply` on the demo face [S5]: the report's contract, the library's
// round trip, bad input as exit code 2 with one message naming the place, warnings for angles
// beyond a face's range.
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <array>
#include <cmath>
#include <map>
#include <fstream>

namespace kao {
namespace {

const std::string kFace = std::string(KAO_SOURCE_DIR) + "/scenes/faces/lee/face.json";
const std::string kLibrary = std::string(KAO_SOURCE_DIR) + "/scenes/expressions/";

nlohmann::json read_json(const std::filesystem::path& p) {
    nlohmann::json j;
    std::ifstream(p) >> j;
    return j;
}

TEST(ExpressionCli, TheLibrarysSmileAppliesWithItsReport) {
    const test::ScratchDir dir("kao_expr_apply");
    const std::string report = (dir / "r.json").string();
    const test::ToolRun r = test::run_tool(KAO_BINARY, "expression apply " + kFace + " " + kLibrary + "smile.json --report " + report, dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = read_json(report);
    for (const char* key : {"face_width", "points", "rebuild_seconds"}) EXPECT_TRUE(j.contains(key)) << key;
    const auto& ch = j["points"]["ch_l"];
    EXPECT_GT(ch["posed"][1].get<double>(), ch["neutral"][1].get<double>() + 0.01 * j["face_width"].get<double>());  // up
    EXPECT_GT(ch["posed"][0].get<double>(), ch["neutral"][0].get<double>());  // out toward the subject's left
    for (int k = 0; k < 3; ++k)  // the nose tip stays
        EXPECT_NEAR(j["points"]["prn"]["posed"][k].get<double>(), j["points"]["prn"]["neutral"][k].get<double>(), 1e-12);
}

// The report's posed points are on the posed surface, the angles' turns included: the jaw's turn
// carries the chin down though the expression (an angle alone) moves no feature point itself.
TEST(ExpressionCli, TheReportsPosedPointsIncludeTheAngles) {
    const test::ScratchDir dir("kao_expr_angles");
    const std::string report = (dir / "r.json").string(), jaw = (dir / "jaw.json").string();
    std::ofstream(jaw) << R"({"kao_expression": 1, "name": "jaw", "angles": {"jaw_deg": 18}, "points": {}})";
    const test::ToolRun r = test::run_tool(KAO_BINARY, "expression apply " + kFace + " " + jaw + " --report " + report, dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = read_json(report);
    const double width = j["face_width"].get<double>();
    const auto& pg = j["points"]["pg"];
    EXPECT_LT(pg["posed"][1].get<double>(), pg["neutral"][1].get<double>() - 0.05 * width);  // the chin goes down
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(pg["solved"][k].get<double>(), pg["neutral"][k].get<double>(), 1e-9 * width);  // before the turn
        EXPECT_NEAR(j["points"]["g"]["posed"][k].get<double>(), j["points"]["g"]["neutral"][k].get<double>(), 1e-12);
    }
}

// `kao expression encode` of posed targets on the demo face, then `apply`: every posed point
// lands where the posed file asked (the round trip, 1e-9 of the face width).
TEST(ExpressionCli, EncodingPosedTargetsAndApplyingThemIsARoundTrip) {
    const test::ScratchDir dir("kao_expr_encode");
    const std::string neutral = (dir / "neutral.json").string();
    ASSERT_EQ(test::run_tool(KAO_BINARY, "build " + kFace + " --report " + neutral, dir).code, 0);
    const nlohmann::json n = read_json(neutral);
    const double width = n["face_width"].get<double>();
    // A pucker: the corners in and forward, the lips forward.
    const std::map<std::string, std::array<double, 3>> moves = {
        {"ch_l", {-0.03, 0, 0.015}}, {"ch_r", {0.03, 0, 0.015}}, {"ls", {0, 0, 0.02}}, {"li", {0, 0, 0.02}}, {"sto", {0, 0, 0.02}}};
    nlohmann::json points = nlohmann::json::object();
    for (const auto& [name, d] : moves) {
        const auto& p = n["points"][name]["surface"];
        points[name] = {p[0].get<double>() + d[0] * width, p[1].get<double>() + d[1] * width, p[2].get<double>() + d[2] * width};
    }
    const std::string posed = (dir / "posed.json").string();
    std::ofstream(posed) << nlohmann::json{{"kao_posed", 1}, {"name", "pucker"}, {"points", points}}.dump();
    const std::string out = (dir / "pucker.json").string();
    const test::ToolRun r = test::run_tool(KAO_BINARY, "expression encode " + kFace + " " + posed + " -o " + out, dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(read_json(out)["points"].size(), moves.size());
    const std::string report = (dir / "r.json").string();
    ASSERT_EQ(test::run_tool(KAO_BINARY, "expression apply " + kFace + " " + out + " --report " + report, dir).code, 0);
    const nlohmann::json rep = read_json(report);
    for (const auto& [name, p] : points.items())
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(rep["points"][name]["solved"][k].get<double>(), p[k].get<double>(), 1e-9 * width) << name;
}

// [S5.2] encode, then apply: the points the posed targets move land on them (the angles' points
// aside: this target file moves the lips and corners of a pucker, no angles).
TEST(ExpressionCli, EncodedPosedTargetsApplyBackOntoTheTargets) {
    const test::ScratchDir dir("kao_expr_encode_apply");
    const std::string targets = std::string(KAO_SOURCE_DIR) + "/tests/integration/data/posed_pucker.json";
    const std::string out = (dir / "pucker.json").string(), report = (dir / "report.json").string();
    const test::ToolRun r = test::run_tool(KAO_BINARY, "expression encode " + kFace + " " + targets + " -o " + out, dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const test::ToolRun a = test::run_tool(KAO_BINARY, "expression apply " + kFace + " " + out + " --report " + report, dir);
    ASSERT_EQ(a.code, 0) << a.err;
    const nlohmann::json posed = read_json(targets), rep = read_json(report);
    ASSERT_FALSE(posed["points"].empty());
    for (const auto& [name, p] : posed["points"].items())
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(rep["points"][name]["solved"][k].get<double>(), p[k].get<double>(), 1e-6) << name;
}

TEST(ExpressionCli, TheLibraryActsAlikeOnAnotherFace) {
    // scenes/faces/lee-wide: the same photographs read 18% wider on the front: a broader face.
    const test::ScratchDir dir("kao_expr_other");
    const std::string wide = std::string(KAO_SOURCE_DIR) + "/scenes/faces/lee-wide/face.json";
    for (const std::string name : {"smile", "pucker", "brow_lower"}) {
        nlohmann::json rep[2];
        for (int k = 0; k < 2; ++k) {
            const std::string report = (dir / (name + std::to_string(k) + ".json")).string();
            const std::string args = "expression apply " + (k == 0 ? kFace : wide) + " " + kLibrary + name + ".json --report " + report;
            ASSERT_EQ(test::run_tool(KAO_BINARY, args, dir).code, 0);
            rep[k] = read_json(report);
        }
        double sab = 0, saa = 0, sbb = 0, moved = 0;
        for (const auto& [point, p] : rep[0]["points"].items())
            for (int i = 0; i < 3; ++i) {
                const double a = (p["posed"][i].get<double>() - p["neutral"][i].get<double>()) / rep[0]["face_width"].get<double>();
                const auto& q = rep[1]["points"][point];
                const double b = (q["posed"][i].get<double>() - q["neutral"][i].get<double>()) / rep[1]["face_width"].get<double>();
                sab += a * b, saa += a * a, sbb += b * b, moved += std::abs(a);
            }
        EXPECT_GT(moved, 0.01) << name;
        // Each face has its own fitted head, so their frames differ more than two analytic
        // shapes' did (pucker measured 0.93); the expressions issue re-encodes the library.
        EXPECT_GE(sab / std::sqrt(saa * sbb), 0.9) << name;
    }
}

TEST(ExpressionCli, BadInputIsExitTwoNamingThePlace) {
    const test::ScratchDir dir("kao_expr_bad");
    auto write = [&](const std::string& name, const nlohmann::json& j) {
        std::ofstream(dir / name) << j.dump();
        return (dir / name).string();
    };
    const std::string unknown = write("u.json", {{"kao_expression", 1}, {"name", "x"},
                                                 {"points", {{"chl_l", {{"alpha", 0}, {"beta", 0}, {"gamma", 0}}}}}});
    test::ToolRun r = test::run_tool(KAO_BINARY, "expression apply " + kFace + " " + unknown, dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("unknown feature point \"chl_l\" (did you mean \"ch_l\"?)"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("/points/chl_l"), std::string::npos) << r.err;

    const std::string fixed = write("f.json", {{"kao_posed", 1}, {"points", {{"prn", {0, 0, 0}}}}});
    r = test::run_tool(KAO_BINARY, "expression encode " + kFace + " " + fixed + " -o " + (dir / "o.json").string(), dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("does not move in expressions"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "o.json"));

    r = test::run_tool(KAO_BINARY, "expression apply " + kFace + " " + kLibrary + "smile.json --weight nan", dir);
    EXPECT_EQ(r.code, 2) << r.err;

    const std::string wide = write("w.json", {{"kao_expression", 1}, {"name", "gape"}, {"angles", {{"jaw_deg", 50}}}});
    r = test::run_tool(KAO_BINARY, "expression apply " + kFace + " " + wide, dir);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("/angles/jaw_deg: 50"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("-5 to 35"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace kao
