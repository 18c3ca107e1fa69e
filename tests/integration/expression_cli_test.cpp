// `kao expression encode` and `apply` on the demo face [S5]: the report's contract, the library's
// round trip, bad input as exit code 2 with one message naming the place, warnings for angles
// beyond a face's range.
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <cmath>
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

TEST(ExpressionCli, EncodingTheLibrarysPosedTargetsGivesTheLibraryFile) {
    const test::ScratchDir dir("kao_expr_encode");
    const std::string out = (dir / "pucker.json").string();
    const test::ToolRun r = test::run_tool(KAO_BINARY, "expression encode " + kFace + " " + kLibrary + "posed/pucker.json -o " + out, dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json mine = read_json(out), library = read_json(kLibrary + "pucker.json");
    ASSERT_EQ(mine["points"].size(), library["points"].size());
    for (const auto& [name, d] : library["points"].items())
        for (const char* k : {"alpha", "beta", "gamma"})
            EXPECT_NEAR(mine["points"][name][k].get<double>(), d[k].get<double>(), 1e-9) << name << " " << k;
    // Applying it puts every posed point where the posed file asked (the round trip, 1e-9).
    const std::string report = (dir / "r.json").string();
    ASSERT_EQ(test::run_tool(KAO_BINARY, "expression apply " + kFace + " " + out + " --report " + report, dir).code, 0);
    const nlohmann::json rep = read_json(report), posed = read_json(kLibrary + "posed/pucker.json");
    const double width = rep["face_width"].get<double>();
    for (const auto& [name, p] : posed["points"].items())
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(rep["points"][name]["posed"][k].get<double>(), p[k].get<double>(), 1e-9 * width) << name;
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
