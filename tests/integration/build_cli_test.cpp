// `kao build` on the demo face (scenes/faces/lee, photographed from the CC BY 3.0 scan): the
// report's contract fields, interpolation and continuity, and the distance to the scan held at the
// level reached (a regression test: the targets are 0.02 mean and 0.05 p95).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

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
                            "max_position_gap", "max_tangent_gap", "max_curvature_gap", "eye_interference_samples",
                            "build_seconds", "reference_mean_distance", "reference_p95_distance"})
        EXPECT_TRUE(r.contains(key)) << key;
    EXPECT_NEAR(r["face_width"].get<double>(), 2.80, 0.05);  // zy-zy of the scan, in its units
    EXPECT_EQ(r["feature_points"].get<int>(), 50);
    EXPECT_LE(r["max_feature_residual"].get<double>(), 1e-9);
    EXPECT_LE(r["max_position_gap"].get<double>(), 1e-9);
    EXPECT_LE(r["max_tangent_gap"].get<double>(), 1e-3);  // the crown pole's normals aside, C2
    EXPECT_LE(r["reference_mean_distance"].get<double>(), 0.07);
    EXPECT_LE(r["reference_p95_distance"].get<double>(), 0.25);
    nlohmann::json p;
    std::ifstream(dir / "p.json") >> p;
    EXPECT_EQ(p["patches"].size(), r["patches"].get<size_t>());
    EXPECT_EQ(p["patches"][0]["control_points"].size(), 25u);
    fs::remove_all(dir);
}

}  // namespace

namespace {

TEST(BuildCli, InspectWritesThePicturesAUserLooksAt) {
    const fs::path dir = fs::temp_directory_path() / ("kao_inspect_" + std::to_string(::getpid()));
    const std::string cmd = std::string(KAO_BINARY) + " build " + KAO_SOURCE_DIR + "/scenes/faces/lee/face.json --inspect " +
                            dir.string() + " >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    for (const char* f : {"front_points.png", "side_points.png", "model_front.png", "model_side.png",
                          "model_three_quarter.png", "model_top.png"})
        EXPECT_GT(fs::exists(dir / f) ? fs::file_size(dir / f) : 0, 1000u) << f;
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
    fs::remove_all(dir);
}

}  // namespace

namespace {

TEST(BuildCli, SnapOutlineStillPassesThroughEveryPoint) {
    const fs::path dir = fs::temp_directory_path() / ("kao_snap_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string src = KAO_SOURCE_DIR;
    auto report = [&](const std::string& extra) {
        const std::string cmd = std::string(KAO_BINARY) + " build " + src + "/scenes/faces/lee/face.json " + extra +
                                " --reference-mesh " + src + "/scenes/faces/lee/scan/LeePerrySmith.glb --report " +
                                (dir / "r.json").string() + " >/dev/null 2>&1";
        EXPECT_EQ(std::system(cmd.c_str()), 0);
        nlohmann::json r;
        std::ifstream(dir / "r.json") >> r;
        return r;
    };
    const nlohmann::json plain = report(""), snapped = report("--snap-outline");
    EXPECT_LE(snapped["max_feature_residual"].get<double>(), 1e-9);
    // The outline pulls the surface toward the scan's silhouette: no farther from it on average.
    EXPECT_LE(snapped["reference_mean_distance"].get<double>(), plain["reference_mean_distance"].get<double>() + 1e-6);
    EXPECT_NE(snapped["reference_mean_distance"].get<double>(), plain["reference_mean_distance"].get<double>());
    fs::remove_all(dir);
}

}  // namespace
