// `kao build` on the demo face (scenes/faces/lee, photographed from the CC BY 3.0 scan): the
// report's contract fields, interpolation and continuity, and the distance to the scan held at the
// issue's targets (0.020 mean, 0.060 p95 of the face width), against the paper's analytic shape.
#include "io/image_input.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;
using kao::test::slurp;

TEST(BuildCli, DemoFaceReportAgainstTheScan) {
    const fs::path dir = fs::temp_directory_path() / ("kao_build_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string src = KAO_SOURCE_DIR;
    const std::string scan = src + "/scenes/faces/lee/scan/LeePerrySmith.glb";  // CC BY 3.0, see its folder
    const std::string cmd = std::string(KAO_BINARY) + " build " + src + "/scenes/faces/lee/face.json --reference-mesh " +
                            scan + " --report " + (dir / "r.json").string() + " --patches-out " +
                            (dir / "p.json").string() + " >" + (dir / "out.txt").string() + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    nlohmann::json r;
    std::ifstream(dir / "r.json") >> r;
    for (const char* key : {"face_width", "feature_points", "patches", "max_feature_residual", "c2_borders", "g1_borders",
                            "max_g1_tangent_gap", "max_position_gap", "max_tangent_gap", "max_curvature_gap", "eye_interference_samples",
                            "build_seconds", "reference_mean_distance", "reference_p95_distance", "open_borders",
                            "seam_borders", "mouth_interference_samples", "teeth_interference_samples", "front_outline_p95",
                            "side_outline_p95"})
        EXPECT_TRUE(r.contains(key)) << key;
    EXPECT_NEAR(r["face_width"].get<double>(), 2.80, 0.05);  // zy-zy of the scan, in its units
    EXPECT_EQ(r["feature_points"].get<int>(), 50);
    EXPECT_LE(r["max_feature_residual"].get<double>(), 1e-9);
    EXPECT_LE(r["max_position_gap"].get<double>(), 1e-9);
    EXPECT_LE(r["max_tangent_gap"].get<double>(), 1e-3);  // the crown pole's normals aside, C2
    // The openings' corners [S3.4]: two eyes and a mouth, two corners each, above and below the
    // seam, joined G1 (tangent planes continuous) and not counted among the C2 borders.
    EXPECT_EQ(r["g1_borders"].get<int>(), 12);
    EXPECT_LE(r["max_g1_tangent_gap"].get<double>(), 1e-6);
    EXPECT_LE(r["max_curvature_gap"].get<double>(), 1e-4);
    // The targets for the demo face against its scan (the head model fitted to the
    // feature points and both photos' silhouettes).
    EXPECT_LE(r["reference_mean_distance"].get<double>(), 0.020);
    EXPECT_LE(r["reference_p95_distance"].get<double>(), 0.060);
    EXPECT_GT(r["reference_points"].get<int>(), 1500);
    // The outline against the photos' silhouettes: the target, 0.01 (the fit measuring its
    // miss across the photos' edges and the net pulled onto them; measured 0.0062 and 0.0094).
    EXPECT_GT(r["front_outline_p95"].get<double>(), 0.0);
    EXPECT_LE(r["front_outline_p95"].get<double>(), 0.01);
    EXPECT_GT(r["side_outline_p95"].get<double>(), 0.0);
    EXPECT_LE(r["side_outline_p95"].get<double>(), 0.01);
    EXPECT_NE(slurp(dir / "out.txt").find("outline against the photos' silhouettes: front p95 "), std::string::npos);
    // The demo face's eyes are opened (its face file), its lips closed: the eye seams are open,
    // the lips' seam meets itself again [S3.4].
    EXPECT_GE(r["open_borders"].get<int>(), 6);
    EXPECT_LT(r["open_borders"].get<int>(), r["seam_borders"].get<int>());
    EXPECT_EQ(r["eye_interference_samples"].get<int>(), 0);
    EXPECT_EQ(r["mouth_interference_samples"].get<int>(), 0);
    EXPECT_EQ(r["teeth_interference_samples"].get<int>(), 0);
    nlohmann::json p;
    std::ifstream(dir / "p.json") >> p;
    EXPECT_EQ(p["patches"].size(), r["patches"].get<size_t>());
    EXPECT_EQ(p["patches"][0]["control_points"].size(), 25u);
    // The parts and the joins other tools read: open edges on the skin, a closed cavity.
    int open_skin_edges = 0, g1_skin_edges = 0, cavity = 0, teeth = 0;
    for (const auto& patch : p["patches"]) {
        const std::string part = patch["part"];
        cavity += part == "cavity";
        teeth += part == "teeth";
        for (const auto& e : patch["edges"]) {
            if (part == "skin") open_skin_edges += e["join"] == "open";
            if (part == "skin") g1_skin_edges += e["join"] == "G1";
            if (part != "skin") {
                EXPECT_NE(e["join"], "G1");
            }
            if (part == "cavity") {
                EXPECT_NE(e["join"], "open");
            }
        }
    }
    EXPECT_EQ(g1_skin_edges, 2 * r["g1_borders"].get<int>());  // each G1 border from both sides
    EXPECT_GT(cavity, 0);
    EXPECT_GT(teeth, 0);
    EXPECT_GE(open_skin_edges, 2 * r["open_borders"].get<int>());  // both sides of each seam span, and the neck
    fs::remove_all(dir);
}

}  // namespace

namespace {

// Pixels of `img` within 0.03 (linear) of `colour` on every channel.
size_t pixels_of_colour(const kao::Image& img, const kao::Vec3f& colour) {
    size_t n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const kao::Vec3f d = img.texel(x, y) - colour;
            n += std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}) < 0.03f;
        }
    return n;
}

// Pixels where two same-sized images differ by more than 0.1 on some channel.
size_t pixels_differing(const kao::Image& a, const kao::Image& b) {
    size_t n = 0;
    for (size_t k = 0; k < a.rgb.size(); k += 3)
        n += std::abs(a.rgb[k] - b.rgb[k]) > 0.1f || std::abs(a.rgb[k + 1] - b.rgb[k + 1]) > 0.1f ||
             std::abs(a.rgb[k + 2] - b.rgb[k + 2]) > 0.1f;
    return n;
}

TEST(BuildCli, InspectWritesThePicturesAUserLooksAt) {
    const fs::path dir = fs::temp_directory_path() / ("kao_inspect_" + std::to_string(::getpid()));
    const std::string lee = std::string(KAO_SOURCE_DIR) + "/scenes/faces/lee/";
    const std::string cmd = std::string(KAO_BINARY) + " build " + lee + "face.json --inspect " + dir.string() +
                            " --reference-mesh " + lee + "scan/LeePerrySmith.glb >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    for (const char* f : {"reference_heat_front.png", "reference_heat_side.png", "front_points.png", "side_points.png",
                          "front_patches.png", "model_front.png", "model_side.png", "model_three_quarter.png", "model_top.png", "model_below.png",
                          "model_back.png", "model_far_side.png", "photo_choice.png", "photo_choice_back.png", "zebra_c2.png",
                          "zebra_g1_bicubic.png", "turntable.png"})
        EXPECT_GT(fs::exists(dir / f) ? fs::file_size(dir / f) : 0, 1000u) << f;
    // The outline is drawn over both photos: its colour (face_inspection.cpp) along the head's
    // sides, hundreds of pixels of it where the photos themselves have next to none.
    const kao::Vec3f outline(1.0f, 0.85f, 0.0f);
    for (const char* photo : {"front", "side"}) {
        const size_t drawn = pixels_of_colour(kao::load_image((dir / (std::string(photo) + "_points.png")).string(), "sRGB"), outline);
        const size_t before = pixels_of_colour(kao::load_image(lee + photo + ".png", "sRGB"), outline);
        EXPECT_GT(drawn, before + 1000) << photo;
    }
    // The bicubic G1 build's reflection lines differ from the C2 build's, the same camera and
    // stripes; and both show stripes (light and dark).
    const kao::Image c2 = kao::load_image((dir / "zebra_c2.png").string(), "sRGB");
    const kao::Image g1 = kao::load_image((dir / "zebra_g1_bicubic.png").string(), "sRGB");
    ASSERT_EQ(c2.rgb.size(), g1.rgb.size());
    EXPECT_GT(pixels_differing(c2, g1), c2.rgb.size() / 3 / 100);  // over 1% of the pixels
    for (const kao::Image* z : {&c2, &g1}) {
        EXPECT_GT(pixels_of_colour(*z, kao::Vec3f(0.9f)), 10000u);
        EXPECT_GT(pixels_of_colour(*z, kao::Vec3f(0.02f)), 10000u);
    }
    // [S4.8] The photo choice: from the front three-quarter view the face reads the front photo
    // (red) and the side of the head the side photo (green); from behind, the side photo (the
    // throat's front at the edge of the view takes the front photo).
    const kao::Vec3f front_red(0.8f, 0.05f, 0.02f), side_green(0.05f, 0.6f, 0.1f);
    const kao::Image choice = kao::load_image((dir / "photo_choice.png").string(), "sRGB");
    const kao::Image back = kao::load_image((dir / "photo_choice_back.png").string(), "sRGB");
    EXPECT_GT(pixels_of_colour(choice, front_red), 10000u);
    EXPECT_GT(pixels_of_colour(choice, side_green), 10000u);
    EXPECT_GT(pixels_of_colour(back, side_green), 30000u);
    EXPECT_LT(pixels_of_colour(back, front_red), pixels_of_colour(back, side_green) / 20);
    // The heat maps: the head in the scale's colours (not the background), and the scale's bar
    // along the bottom, blue at its left end and red at its right.
    for (const char* heat : {"reference_heat_front.png", "reference_heat_side.png"}) {
        const kao::Image h = kao::load_image((dir / heat).string(), "sRGB");
        EXPECT_LT(pixels_of_colour(h, kao::Vec3f(0.18f)), size_t(h.width) * size_t(h.height) * 9 / 10) << heat;
        const kao::Vec3f left = h.texel(42, h.height - 10), right = h.texel(h.width - 42, h.height - 10);
        EXPECT_GT(left.z, left.x + 0.3f) << heat;
        EXPECT_GT(right.x, right.z + 0.3f) << heat;
    }
    // The turntable: four views side by side, each with the head in it, the front unlike the back.
    const kao::Image turn = kao::load_image((dir / "turntable.png").string(), "sRGB");
    ASSERT_EQ(turn.width, 4 * turn.height);
    std::vector<kao::Image> views(4, kao::Image{turn.height, turn.height, {}});
    for (int k = 0; k < 4; ++k)
        for (int y = 0; y < turn.height; ++y)
            views[size_t(k)].rgb.insert(views[size_t(k)].rgb.end(), &turn.rgb[3 * (size_t(y) * size_t(turn.width) + size_t(k * turn.height))],
                                        &turn.rgb[3 * (size_t(y) * size_t(turn.width) + size_t((k + 1) * turn.height))]);
    const size_t area = size_t(turn.height) * size_t(turn.height);
    for (const kao::Image& v : views) EXPECT_LT(pixels_of_colour(v, kao::Vec3f(0.18f)), area * 9 / 10);  // not all background
    EXPECT_GT(pixels_differing(views[0], views[2]), area / 20);
    fs::remove_all(dir);
}

TEST(BuildCli, BadFaceFileIsExitTwoNamingThePoint) {
    const fs::path dir = fs::temp_directory_path() / ("kao_badface_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    nlohmann::json face;
    std::ifstream(std::string(KAO_SOURCE_DIR) + "/scenes/faces/lee/face.json") >> face;
    for (const char* p : {"front", "side"})
        face["photos"][p]["image"] = std::string(KAO_SOURCE_DIR) + "/scenes/faces/lee/" + p + ".png";
    face["photos"]["front"]["points"].erase("ch_l");
    std::ofstream(dir / "face.json") << face.dump();
    const std::string cmd = std::string(KAO_BINARY) + " build " + (dir / "face.json").string() + " 2>" +
                            (dir / "err.txt").string() + " >/dev/null";
    const int status = std::system(cmd.c_str());
    EXPECT_EQ(WEXITSTATUS(status), 2);
    std::stringstream err;
    err << std::ifstream(dir / "err.txt").rdbuf();
    EXPECT_NE(err.str().find("missing landmark \"ch_l\""), std::string::npos) << err.str();
    // A bad texture region [S4.8]: exit code 2, the file and the JSON pointer.
    std::ifstream(std::string(KAO_SOURCE_DIR) + "/scenes/faces/lee/face.json") >> face;
    for (const char* p : {"front", "side"})
        face["photos"][p]["image"] = std::string(KAO_SOURCE_DIR) + "/scenes/faces/lee/" + p + ".png";
    face["texture"] = {{"regions", {{{"region", "neck"}, {"photo", "sid"}}}}};
    std::ofstream(dir / "face.json") << face.dump();
    EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
    std::stringstream region_err;
    region_err << std::ifstream(dir / "err.txt").rdbuf();
    EXPECT_NE(region_err.str().find("face.json: /texture/regions/0/photo: "), std::string::npos) << region_err.str();
    EXPECT_NE(region_err.str().find("did you mean \"side\""), std::string::npos) << region_err.str();
    fs::remove_all(dir);
}

}  // namespace

namespace {

// `kao build` of the demo face with `extra` options, measured against its scan: the report.
nlohmann::json demo_report(const fs::path& dir, const std::string& extra) {
    const std::string src = KAO_SOURCE_DIR;
    const std::string cmd = std::string(KAO_BINARY) + " build " + src + "/scenes/faces/lee/face.json " + extra +
                            " --reference-mesh " + src + "/scenes/faces/lee/scan/LeePerrySmith.glb --report " +
                            (dir / "r.json").string() + " >/dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    nlohmann::json r;
    std::ifstream(dir / "r.json") >> r;
    return r;
}

TEST(BuildCli, SnapOutlineStillPassesThroughEveryPoint) {
    const fs::path dir = fs::temp_directory_path() / ("kao_snap_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    auto report = [&](const std::string& extra) { return demo_report(dir, extra); };
    // S4.2's snapping acts on the analytic shape (the head model follows the silhouettes itself).
    const nlohmann::json plain = report("--analytic-shape"), snapped = report("--analytic-shape --snap-outline");
    EXPECT_LE(snapped["max_feature_residual"].get<double>(), 1e-9);
    // The outline pulls the surface toward the scan's silhouette: no farther from it on average.
    EXPECT_LE(snapped["reference_mean_distance"].get<double>(), plain["reference_mean_distance"].get<double>() + 1e-6);
    EXPECT_NE(snapped["reference_mean_distance"].get<double>(), plain["reference_mean_distance"].get<double>());
    // It pulls the outline onto the photos' silhouettes: the outline figures fall.
    for (const char* figure : {"front_outline_p95", "side_outline_p95"})
        EXPECT_LT(snapped[figure].get<double>(), plain[figure].get<double>()) << figure;
    fs::remove_all(dir);
}

}  // namespace

namespace {

// The fitted head model against the paper's S3.1 analytic profiles, on the same face and scan.
TEST(BuildCli, TheHeadModelComesCloserToTheScanThanTheAnalyticShape) {
    const fs::path dir = fs::temp_directory_path() / ("kao_shape_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    auto report = [&](const std::string& extra) { return demo_report(dir, extra); };
    const nlohmann::json model = report(""), analytic = report("--analytic-shape");
    EXPECT_LE(analytic["max_feature_residual"].get<double>(), 1e-9);
    // Measured: 0.018 / 0.056 against 0.025 / 0.076 (mean / p95 of the face width).
    EXPECT_LT(model["reference_mean_distance"].get<double>(), 0.8 * analytic["reference_mean_distance"].get<double>());
    EXPECT_LT(model["reference_p95_distance"].get<double>(), 0.8 * analytic["reference_p95_distance"].get<double>());
    for (const char* figure : {"front_outline_p95", "side_outline_p95"})
        EXPECT_LT(model[figure].get<double>(), 0.6 * analytic[figure].get<double>()) << figure;
    fs::remove_all(dir);
}

TEST(BuildCli, AMissingHeadModelIsExitTwoNamingIt) {
    const std::string src = KAO_SOURCE_DIR;
    const fs::path out = fs::temp_directory_path() / ("kao_nomodel_" + std::to_string(::getpid()) + ".txt");
    const std::string cmd = "KAO_HEAD_MODEL=/nonexistent/model " + std::string(KAO_BINARY) + " build " + src +
                            "/scenes/faces/lee/face.json >" + out.string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2);
    std::stringstream text;
    text << std::ifstream(out).rdbuf();
    EXPECT_NE(text.str().find("/nonexistent/model/ict-face-light.glb"), std::string::npos) << text.str();
    fs::remove(out);
}

}  // namespace
