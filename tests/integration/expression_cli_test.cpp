// `kao expression encode` and `apply` on the demo face [S5]: the report's contract, the library's
// round trip, bad input as exit code 2 with one message naming the place, warnings for angles
// beyond a face's range; `kao expression sheet`'s contact sheet (issue 13): its grid, the tiles
// against the neutral's, its bad input.
#include "io/image_input.h"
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
    // Issue 13's target: both corners up and outward by at least 6% of the face width, the cheeks
    // (orbitale) up; the nose tip, which rides on the measured motion, by far less.
    const double width = j["face_width"].get<double>();
    auto moved = [&](const char* name) {
        const auto& p = j["points"][name];
        return Vec3d(p["posed"][0].get<double>() - p["neutral"][0].get<double>(), p["posed"][1].get<double>() - p["neutral"][1].get<double>(),
                     p["posed"][2].get<double>() - p["neutral"][2].get<double>()) / width;
    };
    for (const char* side : {"_l", "_r"}) {
        const Vec3d corner = moved(("ch" + std::string(side)).c_str()), cheek = moved(("or" + std::string(side)).c_str());
        const double out = side[1] == 'l' ? corner.x : -corner.x;  // toward the corner's own side
        EXPECT_GT(corner.y, 0.0) << side;
        EXPECT_GT(out, 0.0) << side;
        EXPECT_GE(std::hypot(out, corner.y), 0.06) << side;
        EXPECT_GT(cheek.y, 0.01) << side;
    }
    EXPECT_LT(moved("prn").length(), 0.01);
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

// The contact sheet's tiles (inspection/expression_sheet's default layout: 8 to a row, 240x260
// pictures over 40 px bands).
constexpr int kTileColumns = 8, kTileWidth = 240, kPictureHeight = 260, kTileHeight = 300;

// The share of tile `a`'s and tile `b`'s pixels in the picture's rectangle [x0, x1) x [y0, y1) that
// differ by more than 0.05 on some channel.
double differing_share(const Image& sheet, int a, int b, int x0, int y0, int x1, int y1) {
    size_t n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const Vec3f pa = sheet.texel(a % kTileColumns * kTileWidth + x, a / kTileColumns * kTileHeight + y);
            const Vec3f pb = sheet.texel(b % kTileColumns * kTileWidth + x, b / kTileColumns * kTileHeight + y);
            n += std::abs(pa.x - pb.x) > 0.05f || std::abs(pa.y - pb.y) > 0.05f || std::abs(pa.z - pb.z) > 0.05f;
        }
    return double(n) / double((x1 - x0) * (y1 - y0));
}

// Pixels of tile `t`'s name band brighter than 0.3 (the name written in light grey on near-black).
size_t label_pixels(const Image& sheet, int t) {
    size_t n = 0;
    for (int y = kPictureHeight; y < kTileHeight; ++y)
        for (int x = 0; x < kTileWidth; ++x)
            n += sheet.texel(t % kTileColumns * kTileWidth + x, t / kTileColumns * kTileHeight + y).y > 0.3f;
    return n;
}

// A small library (a folder of three, one a mix of the ARKit set, and one file named on its own):
// the neutral face first, the folder's files by name, then the file; neutral.json's tile is the
// neutral's pixel for pixel, jawOpen's and the mixed smile's differ from it around the mouth but
// not on the forehead (one camera for every tile), and every tile is named.
TEST(ExpressionCli, TheSheetTilesTheNeutralFaceAndEachExpression) {
    const test::ScratchDir dir("kao_expr_sheet");
    const std::filesystem::path lib = dir / "lib";
    std::filesystem::create_directories(lib);
    const std::string arkit = kLibrary + "arkit/";
    std::filesystem::copy_file(kLibrary + "neutral.json", lib / "neutral.json");  // plain files (a copied mix
    std::filesystem::copy_file(arkit + "jawOpen.json", lib / "jawOpen.json");     // would lose its parts)
    std::ofstream(lib / "smile_mix.json") << nlohmann::json{
        {"kao_expression", 1}, {"name", "smile_mix"},
        {"mix", {{arkit + "mouthSmileLeft", 1.0}, {arkit + "mouthSmileRight", 1.0}}}}.dump();
    const std::string out = (dir / "sheet").string();
    const test::ToolRun r = test::run_tool(
        KAO_BINARY, "expression sheet " + kFace + " " + lib.string() + " " + arkit + "eyeBlinkLeft.json --inspect " + out, dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("5 tiles"), std::string::npos) << r.out;
    const Image front = load_image(out + "/contact-sheet.png", "sRGB");
    const Image three_quarter = load_image(out + "/contact-sheet-three-quarter.png", "sRGB");
    for (const Image* sheet : {&front, &three_quarter}) {  // one row of 8 tiles
        EXPECT_EQ(sheet->width, kTileColumns * kTileWidth);
        EXPECT_EQ(sheet->height, kTileHeight);
        for (int t = 0; t < 5; ++t) EXPECT_GT(label_pixels(*sheet, t), 50u) << t;
        for (int t = 5; t < 8; ++t) EXPECT_EQ(label_pixels(*sheet, t), 0u) << t;  // the row's empty tiles
    }
    // Tiles: 0 the neutral face, 1 jawOpen, 2 neutral, 3 smile_mix, 4 eyeBlinkLeft.
    EXPECT_EQ(differing_share(front, 2, 0, 0, 0, kTileWidth, kPictureHeight), 0.0);
    EXPECT_EQ(differing_share(three_quarter, 2, 0, 0, 0, kTileWidth, kPictureHeight), 0.0);
    const int mouth[4] = {70, 150, 170, 235}, forehead[4] = {70, 15, 170, 60};
    // (Measured on lee: 62% of jawOpen's mouth area, 10% of the mixed smile's, none of their foreheads.)
    for (const auto& [t, least] : {std::pair<int, double>{1, 0.3}, {3, 0.05}}) {
        EXPECT_GT(differing_share(front, t, 0, mouth[0], mouth[1], mouth[2], mouth[3]), least) << t;
        EXPECT_LT(differing_share(front, t, 0, forehead[0], forehead[1], forehead[2], forehead[3]), 0.01) << t;
    }
    EXPECT_GT(differing_share(front, 1, 3, mouth[0], mouth[1], mouth[2], mouth[3]), 0.3);  // not the same motion
    EXPECT_GT(differing_share(front, 4, 0, 0, 0, kTileWidth, kPictureHeight), 0.005);   // the left lid closes
}

// --weight reaches every tile: at 0, jaw_open's and smile's tiles are the neutral's pixel for pixel.
TEST(ExpressionCli, TheSheetsWeightActsOnEveryTile) {
    const test::ScratchDir dir("kao_expr_sheet_weight");
    const std::string out = (dir / "sheet").string();
    const test::ToolRun r = test::run_tool(
        KAO_BINARY, "expression sheet " + kFace + " " + kLibrary + "jaw_open.json " + kLibrary + "smile.json --weight 0 --inspect " + out, dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const Image front = load_image(out + "/contact-sheet.png", "sRGB");
    for (int t : {1, 2}) EXPECT_EQ(differing_share(front, t, 0, 0, 0, kTileWidth, kPictureHeight), 0.0) << t;
}

TEST(ExpressionCli, ASheetOfAnEmptyFolderOrABadFileIsExitTwoNamingIt) {
    const test::ScratchDir dir("kao_expr_sheet_bad");
    const std::filesystem::path empty = dir / "empty", broken = dir / "broken";
    std::filesystem::create_directories(empty);
    std::filesystem::create_directories(broken);
    std::ofstream(empty / "README.md") << "no expressions here\n";
    std::ofstream(broken / "smile.json") << "{\"kao_expression\": 1, \"name\": ";
    const std::string out = " --inspect " + (dir / "out").string();
    test::ToolRun r = test::run_tool(KAO_BINARY, "expression sheet " + kFace + " " + empty.string() + out, dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find(empty.string() + ": no expression files"), std::string::npos) << r.err;
    r = test::run_tool(KAO_BINARY, "expression sheet " + kFace + " " + kLibrary + "smile.json " + broken.string() + out, dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find((broken / "smile.json").string()), std::string::npos) << r.err;
    r = test::run_tool(KAO_BINARY, "expression sheet " + kFace + " " + (dir / "missing.json").string() + out, dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("missing.json: no expression file or library folder here"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / "contact-sheet.png"));
}

}  // namespace
}  // namespace kao
