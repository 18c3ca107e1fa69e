// EditSession [S4.7]: moves, undo and redo, save keeping the file's other bytes, a point outside
// its photo reported against its landmark, a new face file from two photos with the fitted
// head's suggestions, and the rendered views.
#include "base/error.h"
#include "edit/edit_session.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace kao {
namespace {

namespace fs = std::filesystem;

const fs::path kLee = fs::path(KAO_SOURCE_DIR) / "scenes/faces/lee";

// A copy of the demo face (file and photos) in a scratch folder: never the scenes/ file.
fs::path demo_copy(const test::ScratchDir& dir) {
    for (const char* f : {"face.json", "front.png", "side.png"}) fs::copy_file(kLee / f, dir / f);
    return dir / "face.json";
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

nlohmann::json point(const nlohmann::json& state, const char* photo, const char* name) {
    return state["photos"][photo]["points"][name];
}

TEST(EditSession, MoveUndoRedoRebuild) {
    const test::ScratchDir dir("edit_move");
    EditSession s(demo_copy(dir).string());
    ASSERT_TRUE(s.preview().built());
    EXPECT_FALSE(s.dirty());
    const nlohmann::json before = point(s.state(), "front", "prn");
    const unsigned long g0 = s.generation();
    s.move_point(true, "prn", Vec2d(before[0].get<double>() + 4.0, before[1].get<double>() - 2.0));
    EXPECT_TRUE(s.dirty());
    EXPECT_GT(s.generation(), g0);
    EXPECT_TRUE(s.preview().built());
    EXPECT_NEAR(point(s.state(), "front", "prn")[0].get<double>(), before[0].get<double>() + 4.0, 0.006);
    ASSERT_TRUE(s.undo());
    EXPECT_EQ(point(s.state(), "front", "prn"), before);
    EXPECT_FALSE(s.dirty());
    EXPECT_FALSE(s.undo());
    ASSERT_TRUE(s.redo());
    EXPECT_NE(point(s.state(), "front", "prn"), before);
    EXPECT_FALSE(s.redo());
    // A new move after an undo drops the redo.
    s.undo();
    s.move_point(true, "sn", Vec2d(540, 414));
    EXPECT_FALSE(s.state()["can_redo"].get<bool>());
}

TEST(EditSession, AMoveKeepsTheFittedHeadUntilARefit) {
    const test::ScratchDir dir("edit_refit");
    EditSession s(demo_copy(dir).string());
    EXPECT_TRUE(s.preview().head_fitted());
    s.move_point(true, "zy_l", Vec2d(712, 335));
    EXPECT_FALSE(s.preview().head_fitted());
    EXPECT_FALSE(s.state()["head_fitted"].get<bool>());
    ASSERT_TRUE(s.preview().built());
    const std::vector<unsigned char> kept = s.view_png({});
    s.refit_head();
    EXPECT_TRUE(s.preview().head_fitted());
    EXPECT_NE(s.view_png({}), kept);  // the refitted head moves the cheek's surroundings too
}


TEST(EditSession, ARefitRunsBesideMovesAndItsHeadIsTakenForTheirPoints) {
    const test::ScratchDir dir("edit_background_refit");
    EditSession s(demo_copy(dir).string());
    EXPECT_FALSE(s.start_refit().valid());  // fitted to these points already: nothing to wait for
    s.move_point(true, "zy_l", Vec2d(712, 335));
    const std::shared_future<void> done = s.start_refit();
    ASSERT_TRUE(done.valid());
    EXPECT_TRUE(s.refitting());
    EXPECT_TRUE(s.state()["refitting"].get<bool>());
    // Moves, undo and views go on with the head the preview has, the fit still running.
    s.move_point(true, "sn", Vec2d(540, 414));
    EXPECT_TRUE(s.preview().built());
    EXPECT_FALSE(s.view_png({}).empty());
    const unsigned long before = s.generation();
    done.wait();
    ASSERT_TRUE(s.take_refit());
    EXPECT_FALSE(s.refitting());
    EXPECT_GT(s.generation(), before);
    // Its fit was of the points before sn moved: the head is taken for the points as they are.
    EXPECT_FALSE(s.preview().head_fitted());
    EXPECT_TRUE(s.preview().built());
    EXPECT_EQ(point(s.state(), "front", "sn"), nlohmann::json({540.0, 414.0}));
    EXPECT_FALSE(s.take_refit());  // taken once
    // A refit of the points as they are is the preview itself.
    s.refit_head();
    EXPECT_TRUE(s.preview().head_fitted());
    EXPECT_FALSE(s.start_refit().valid());
}
TEST(EditSession, SaveChangesOnlyTheMovedPoint) {
    const test::ScratchDir dir("edit_save");
    const fs::path face = demo_copy(dir);
    const std::string original = test::slurp(face);
    EditSession s(face.string());
    s.move_point(true, "prn", Vec2d(545.25, 383.3556465472883));  // x moves; y as it was
    s.save();
    EXPECT_FALSE(s.dirty());
    const std::string saved = test::slurp(face);
    const std::vector<std::string> a = lines_of(original), b = lines_of(saved);
    ASSERT_EQ(a.size(), b.size());
    std::vector<size_t> changed;
    for (size_t i = 0; i < a.size(); ++i)
        if (a[i] != b[i]) changed.push_back(i);
    ASSERT_EQ(changed.size(), 2u) << saved;  // prn's x and y lines (y is rounded to a hundredth)
    EXPECT_NE(b[changed[0]].find("545.25"), std::string::npos) << b[changed[0]];
    nlohmann::json expect = nlohmann::json::parse(original);
    expect["photos"]["front"]["points"]["prn"] = {545.25, 383.36};
    EXPECT_EQ(nlohmann::json::parse(saved), expect);
    EXPECT_EQ(saved.back(), '\n');
}

TEST(EditSession, SaveKeepsCorrectionsAndParameters) {
    const test::ScratchDir dir("edit_keep");
    const fs::path face = demo_copy(dir);
    nlohmann::json j = nlohmann::json::parse(test::slurp(face));
    j["teeth"] = {{"enabled", true}, {"depth", 0.3}};
    j["local_corrections"] = {{{"control", {5, 7}}, {"offset", {0.01, 0.0, -0.02}}}};
    std::ofstream(face) << j.dump(2) << "\n";
    const std::string original = test::slurp(face);
    EditSession s(face.string());
    s.move_point(false, "prn", Vec2d(600, 380));
    s.save();
    nlohmann::json saved = nlohmann::json::parse(test::slurp(face));
    EXPECT_EQ(saved["teeth"], j["teeth"]);
    EXPECT_EQ(saved["local_corrections"], j["local_corrections"]);
    EXPECT_EQ(saved["eyes"], j["eyes"]);
    saved["photos"]["side"]["points"]["prn"] = j["photos"]["side"]["points"]["prn"];
    EXPECT_EQ(saved, j);
}

TEST(EditSession, PointOutsideItsPhotoIsAProblemNamingIt) {
    const test::ScratchDir dir("edit_outside");
    EditSession s(demo_copy(dir).string());
    s.move_point(true, "ch_l", Vec2d(-30, 470));
    const std::vector<PointProblem> p = s.problems();
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0].landmark, "ch_l");
    EXPECT_EQ(p[0].photo, "front");
    EXPECT_NE(p[0].message.find("outside the front photo"), std::string::npos) << p[0].message;
    EXPECT_FALSE(s.state()["built"].get<bool>());
    EXPECT_EQ(s.state()["problems"][0]["landmark"], "ch_l");
    s.undo();
    EXPECT_TRUE(s.problems().empty());
    EXPECT_TRUE(s.state()["built"].get<bool>());
}

TEST(EditSession, LeftAndRightSwappedIsAProblemNamingThePoint) {
    const test::ScratchDir dir("edit_swapped");
    EditSession s(demo_copy(dir).string());
    s.move_point(true, "ex_l", Vec2d(400, 320));  // left of ex_r (432 px) on the front photo
    const std::vector<PointProblem> p = s.problems();
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0].landmark, "ex_l");
    EXPECT_EQ(p[0].photo, "front");
    EXPECT_NE(p[0].message.find("left and right swapped"), std::string::npos) << p[0].message;
    EXPECT_EQ(p[0].message.find(dir.path.string()), std::string::npos) << "the page shows the message without the file";
}

TEST(EditSession, LandmarkNotOnThatPhotoIsAnInputError) {
    const test::ScratchDir dir("edit_wrong_photo");
    EditSession s(demo_copy(dir).string());
    EXPECT_THROW(s.move_point(true, "se", Vec2d(500, 300)), InputError);  // sellion: side photo only
    EXPECT_THROW(s.move_point(false, "en_r", Vec2d(500, 300)), InputError);  // front photo only
    EXPECT_THROW(s.move_point(true, "nose", Vec2d(500, 300)), InputError);
    EXPECT_FALSE(s.dirty());
}

TEST(EditSession, NewFaceFromTwoPhotosSuggestsTheUnplacedPoints) {
    const test::ScratchDir dir("edit_new");
    const nlohmann::json demo = nlohmann::json::parse(test::slurp(kLee / "face.json"));
    const fs::path face = dir / "new/face.json";
    EditSession::create_face_file(face.string(), (kLee / "front.png").string(), (kLee / "side.png").string());
    EXPECT_THROW(EditSession::create_face_file(face.string(), (kLee / "front.png").string(), (kLee / "side.png").string()),
                 InputError);
    EditSession s(face.string());
    nlohmann::json st = s.state();
    EXPECT_EQ(st["to_place"].size(), 43u + 27u);
    EXPECT_EQ(st["to_place"][0]["name"], "v");
    EXPECT_FALSE(st["built"].get<bool>());
    EXPECT_TRUE(st["photos"]["front"]["predicted"].empty());
    // A few points on both photos and the eye and mouth corners: enough for the head fit.
    for (const char* n : {"v", "g", "n", "sn", "sto", "gn"})
        for (const char* photo : {"front", "side"}) {
            const nlohmann::json& p = demo["photos"][photo]["points"][n];
            s.move_point(std::string(photo) == "front", n, Vec2d(p[0].get<double>(), p[1].get<double>()));
        }
    for (const char* n : {"ex_l", "ex_r", "ch_l", "ch_r", "zy_l", "zy_r"}) {
        const nlohmann::json& p = demo["photos"]["front"]["points"][n];
        s.move_point(true, n, Vec2d(p[0].get<double>(), p[1].get<double>()));
    }
    st = s.state();
    EXPECT_EQ(st["to_place"].size(), 70u - 18u);
    EXPECT_TRUE(s.problems().empty());
    // The fitted head's guess for the nose tip and the inner eye corners, against where the demo
    // file has them (the photos are 1103 px wide).
    for (const char* n : {"prn", "en_l", "en_r", "ls"}) {
        const nlohmann::json& guess = st["photos"]["front"]["predicted"][n];
        ASSERT_TRUE(guess.is_array()) << n;
        const nlohmann::json& truth = demo["photos"]["front"]["points"][n];
        EXPECT_NEAR(guess[0].get<double>(), truth[0].get<double>(), 20.0) << n;
        EXPECT_NEAR(guess[1].get<double>(), truth[1].get<double>(), 20.0) << n;
    }
    EXPECT_TRUE(st["photos"]["side"]["predicted"].contains("prn"));
    EXPECT_FALSE(st["photos"]["front"]["predicted"].contains("g"));  // placed: no guess
    s.save();
    const nlohmann::json saved = nlohmann::json::parse(test::slurp(face));
    // A photo outside the new file's folder is named by its absolute path.
    EXPECT_TRUE(fs::equivalent(saved["photos"]["front"]["image"].get<std::string>(), kLee / "front.png"));
    EXPECT_EQ(saved["photos"]["front"]["points"].size(), 12u);
}

TEST(EditSession, ViewsDifferByAngleKindAndExpression) {
    const test::ScratchDir dir("edit_views");
    EditOptions o;
    o.view_size = 96;
    o.expressions_dir = (fs::path(KAO_SOURCE_DIR) / "scenes/expressions").string();
    EditSession s(demo_copy(dir).string(), o);
    ViewRequest front;
    const std::vector<unsigned char> a = s.view_png(front);
    ASSERT_GT(a.size(), 8u);
    EXPECT_EQ(std::string(a.begin() + 1, a.begin() + 4), "PNG");
    ViewRequest side = front;
    side.yaw_deg = -90;
    ViewRequest zebra = front;
    zebra.kind = ViewKind::Zebra;
    ViewRequest smile = front;
    smile.expression = "jaw_open";
    smile.weight = 1;
    EXPECT_NE(s.view_png(side), a);
    EXPECT_NE(s.view_png(zebra), a);
    EXPECT_NE(s.view_png(smile), a);
    EXPECT_EQ(s.view_png(front), a);  // the same view renders the same
    smile.expression = "no_such";
    EXPECT_THROW(s.view_png(smile), InputError);
}

}  // namespace
}  // namespace kao
