// Face files: a complete file loads; each class of bad face file gets one clear message naming the
// file and the landmark or photo.
#include "base/error.h"
#include "face/landmarks.h"
#include "io/face_file.h"
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <filesystem>
#include <fstream>

namespace kao {
namespace {

namespace fs = std::filesystem;

struct FaceFileTest : ::testing::Test {
    fs::path dir = fs::temp_directory_path() / ("kao_face_file_" + std::to_string(::getpid()));
    nlohmann::json face;

    void SetUp() override {
        fs::create_directories(dir);
        write_png(dir / "front.png", 200, 300);
        write_png(dir / "side.png", 180, 300);
        face = {{"kao_face", 1}, {"name", "t"}};
        nlohmann::json front = {{"image", "front.png"}, {"points", nlohmann::json::object()}};
        nlohmann::json side = {{"image", "side.png"}, {"shows", "right"}, {"points", nlohmann::json::object()}};
        int k = 0;
        for (const Landmark& l : landmark_table()) {
            ++k;
            // The subject's left on the image's right.
            const double x = l.side == Side::Medial ? 100 : l.side == Side::Left ? 130 + k % 40 : 70 - k % 40;
            if (l.on_front) front["points"][l.name] = {x, 20 + (k * 7) % 260};
            if (l.on_side && l.side != Side::Left) side["points"][l.name] = {40 + k % 100, 20 + (k * 7) % 260};
        }
        face["photos"] = {{"front", front}, {"side", side}};
    }
    void TearDown() override { fs::remove_all(dir); }

    static void write_png(const fs::path& p, int w, int h) {
        auto out = OIIO::ImageOutput::create(p.string());
        OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::UINT8);
        std::vector<unsigned char> px(size_t(w) * h * 3, 128);
        out->open(p.string(), spec);
        out->write_image(OIIO::TypeDesc::UINT8, px.data());
        out->close();
    }
    std::string save() {
        const fs::path p = dir / "face.json";
        std::ofstream(p) << face.dump(1);
        return p.string();
    }
    std::string error() {
        try {
            load_face_file(save());
        } catch (const InputError& e) {
            return e.what();
        }
        return "no error";
    }
};

TEST_F(FaceFileTest, ACompleteFaceFileLoads) {
    const FaceDescription f = load_face_file(save());
    EXPECT_EQ(f.name, "t");
    EXPECT_EQ(f.photos.front.width, 200);
    EXPECT_EQ(f.photos.side.height, 300);
    EXPECT_EQ(f.photos.shows, ShownSide::Right);
    EXPECT_EQ(f.photos.front.points.size(), 43u);
    EXPECT_EQ(f.photos.side.points.size(), 27u);
    EXPECT_EQ(f.photos.front.color_space, "sRGB");
}

TEST_F(FaceFileTest, UnknownLandmarkSuggestsTheClosest) {
    face["photos"]["front"]["points"]["prnn"] = {1, 1};
    EXPECT_NE(error().find("/photos/front/points/prnn: unknown landmark \"prnn\" (did you mean \"prn\"?)"),
              std::string::npos) << error();
}

TEST_F(FaceFileTest, MissingLandmarkIsNamed) {
    face["photos"]["front"]["points"].erase("ex_l");
    const std::string e = error();
    EXPECT_NE(e.find("face.json: /photos/front/points: missing landmark \"ex_l\""), std::string::npos) << e;
}

TEST_F(FaceFileTest, PointOutsideItsPhoto) {
    face["photos"]["side"]["points"]["prn"] = {181, 10};
    const std::string e = error();
    EXPECT_NE(e.find("/photos/side/points/prn: landmark \"prn\" at [181"), std::string::npos) << e;
    EXPECT_NE(e.find("outside the side photo (180x300)"), std::string::npos) << e;
}

TEST_F(FaceFileTest, LeftAndRightSwapped) {
    std::swap(face["photos"]["front"]["points"]["ex_l"], face["photos"]["front"]["points"]["ex_r"]);
    const std::string e = error();
    EXPECT_NE(e.find("/photos/front/points/ex_l: landmark \"ex_l\" is left of \"ex_r\""), std::string::npos) << e;
    EXPECT_NE(e.find("left and right swapped?"), std::string::npos) << e;
}

TEST_F(FaceFileTest, MissingPhotoNamesTheFile) {
    face["photos"]["side"]["image"] = "nowhere.png";
    const std::string e = error();
    EXPECT_NE(e.find("/photos/side/image: cannot read the photo"), std::string::npos) << e;
    EXPECT_NE(e.find("nowhere.png"), std::string::npos) << e;
}

TEST_F(FaceFileTest, AShotFileIsNamedAsOne) {
    face = {{"kao_shot", 1}, {"camera", nlohmann::json::object()}};
    const std::string e = error();
    EXPECT_NE(e.find("face.json: this is a shot file"), std::string::npos) << e;
    EXPECT_NE(e.find("expected a face file"), std::string::npos) << e;
}

TEST_F(FaceFileTest, HiddenSidePointOnTheSidePhoto) {
    face["photos"]["side"]["points"]["ex_l"] = {10, 10};
    EXPECT_NE(error().find("landmark \"ex_l\" is not entered on the side photo (it shows the subject's right side)"),
              std::string::npos) << error();
}

TEST_F(FaceFileTest, NotANumberIsASyntaxErrorWithItsPlace) {
    std::string text = face.dump(1);
    const std::string key = "\"prn\": [";
    text.replace(text.find(key) + key.size(), 3, "NaN");
    std::ofstream(dir / "face.json") << text;
    try {
        load_face_file((dir / "face.json").string());
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/photos/"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("line"), std::string::npos) << e.what();
    }
}

TEST_F(FaceFileTest, ShowsMustBeLeftOrRight) {
    face["photos"]["side"]["shows"] = "back";
    EXPECT_NE(error().find("/photos/side/shows: expected \"right\" or \"left\", got \"back\""), std::string::npos)
        << error();
}

TEST_F(FaceFileTest, BuildParametersLoad) {
    face["eyes"] = {{"upper_lid_deg", 25}, {"lower_lid_deg", 3}, {"radius_per_eye_width", 0.4}};
    face["mouth"] = {{"lips_part_deg", 4}};
    face["teeth"] = {{"enabled", false}, {"height", 0.25}};
    face["texture"] = {{"blend", "front"}};
    face["global_offsets"] = {{{"control", {3, 2}}, {"offset_xz", {0.01, -0.02}}}};
    face["local_corrections"] = {{{"control", {40, 12}}, {"offset", {0.0, 0.001, 0.002}}}};
    const FaceDescription d = load_face_file(save());
    EXPECT_EQ(d.params.lids.upper_deg, 25);
    EXPECT_EQ(d.params.lids.lower_deg, 3);
    EXPECT_EQ(d.params.eyes.radius_per_eye_width, 0.4);
    EXPECT_EQ(d.params.mouth.lips_part_deg, 4);
    EXPECT_FALSE(d.params.teeth.enabled);
    EXPECT_EQ(d.params.teeth.height, 0.25);
    EXPECT_EQ(d.params.texture.blend, PhotoBlend::Front);
    EXPECT_EQ(d.params.global_offsets.at({3, 2}).y, -0.02);
    EXPECT_EQ(d.params.local_corrections.at({40, 12}).z, 0.002);
}

TEST_F(FaceFileTest, BadBuildParametersNameTheirPlace) {
    face["eyes"] = {{"upper_lid_deg", 95}};
    EXPECT_NE(error().find("/eyes/upper_lid_deg"), std::string::npos) << error();
    face["eyes"] = {{"uper_lid_deg", 5}};
    EXPECT_NE(error().find("upper_lid_deg"), std::string::npos) << error();  // did you mean
    face.erase("eyes");
    face["texture"] = {{"blend", "both"}};
    EXPECT_NE(error().find("/texture/blend"), std::string::npos) << error();
    face.erase("texture");
    face["local_corrections"] = {{{"control", {4, 0}}, {"offset", {0, 0, 0}}}};
    EXPECT_NE(error().find("/local_corrections/0/control/1"), std::string::npos) << error();
}

}  // namespace
}  // namespace kao
