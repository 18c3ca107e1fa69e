// The face file's texture object [S4.8]: the blend rule, the band and the region overrides load;
// each kind of mistake is an InputError naming the file and its JSON pointer.
#include "base/error.h"
#include "face/photo_regions.h"
#include "io/face_texture.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

TextureParameters read(const std::string& texture_json) {
    const JsonDocument doc("{\"texture\": " + texture_json + "}", "face.json");
    return read_face_texture(doc.root().at("texture"));
}

// The error's "<pointer>: <what>", after checking that it names the file.
std::string error_of(const std::string& texture_json) {
    try {
        read(texture_json);
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "face.json");
        return e.where() + ": " + e.what();
    }
    ADD_FAILURE() << "no error for " << texture_json;
    return "";
}

TEST(FaceTexture, DefaultsAreThePerPatchChoiceByNormal) {
    const TextureParameters p = read("{}");
    EXPECT_EQ(p.blend, PhotoBlend::Normal);
    EXPECT_EQ(p.band_patches, 3);
    EXPECT_TRUE(p.regions.empty());
}

TEST(FaceTexture, RegionsLoadNamedOrByParameters) {
    const TextureParameters p = read(R"({"blend": "normal", "band_patches": 5, "regions": [
        {"region": "neck", "photo": "front"},
        {"u": [0.9, 0.1], "w": [0.2, 0.4], "photo": "blend"},
        {"w": [0.7, 1], "photo": "normal"},
        {"u": [0.4, 0.6], "photo": "side"}]})");
    EXPECT_EQ(p.band_patches, 5);
    ASSERT_EQ(p.regions.size(), 4u);
    EXPECT_EQ(p.regions[0].w0, neck_region().w0);
    EXPECT_EQ(p.regions[0].photo, PhotoSource::Front);
    EXPECT_EQ(p.regions[1].u0, 0.9);  // wraps through the back
    EXPECT_TRUE(p.regions[1].contains(0.95, 0.3));
    EXPECT_TRUE(p.regions[1].contains(0.05, 0.3));
    EXPECT_FALSE(p.regions[1].contains(0.5, 0.3));
    EXPECT_EQ(p.regions[1].photo, PhotoSource::Blend);
    EXPECT_FALSE(p.regions[2].photo.has_value());  // "normal": the patch's own choice
    EXPECT_EQ(p.regions[2].u0, 0.0);
    EXPECT_EQ(p.regions[2].u1, 1.0);
    EXPECT_EQ(p.regions[3].w1, 1.0);
    EXPECT_EQ(p.regions[3].photo, PhotoSource::Side);
    EXPECT_EQ(read(R"({"blend": "side"})").blend, PhotoBlend::Side);
}

TEST(FaceTexture, MistakesNameTheirPointer) {
    EXPECT_NE(error_of(R"({"blend": "both"})").find("/texture/blend"), std::string::npos);
    EXPECT_NE(error_of(R"({"bland": "front"})").find("did you mean \"blend\""), std::string::npos);
    EXPECT_NE(error_of(R"({"band_patches": 0})").find("/texture/band_patches"), std::string::npos);
    EXPECT_NE(error_of(R"({"band_patches": 2.5})").find("/texture/band_patches"), std::string::npos);
    EXPECT_NE(error_of(R"({"regions": {"u": [0, 1]}})").find("/texture/regions"), std::string::npos);
    const std::string no_photo = error_of(R"({"regions": [{"u": [0, 0.5]}]})");
    EXPECT_NE(no_photo.find("/texture/regions/0"), std::string::npos) << no_photo;
    EXPECT_NE(no_photo.find("photo"), std::string::npos) << no_photo;
    const std::string bad_photo = error_of(R"({"regions": [{"u": [0, 0.5], "photo": "sid"}]})");
    EXPECT_NE(bad_photo.find("/texture/regions/0/photo"), std::string::npos) << bad_photo;
    EXPECT_NE(bad_photo.find("did you mean \"side\""), std::string::npos) << bad_photo;
    const std::string bad_name = error_of(R"({"regions": [{"region": "nek", "photo": "side"}]})");
    EXPECT_NE(bad_name.find("/texture/regions/0/region"), std::string::npos) << bad_name;
    EXPECT_NE(bad_name.find("did you mean \"neck\""), std::string::npos) << bad_name;
    EXPECT_NE(error_of(R"({"regions": [{"region": "neck", "u": [0, 1], "photo": "side"}]})").find("/texture/regions/0"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"regions": [{"u": [0, 1.5], "photo": "side"}]})").find("/texture/regions/0/u/1"), std::string::npos);
    EXPECT_NE(error_of(R"({"regions": [{"u": [0.3], "photo": "side"}]})").find("/texture/regions/0/u"), std::string::npos);
    EXPECT_NE(error_of(R"({"regions": [{"u": [0.3, 0.3], "photo": "side"}]})").find("/texture/regions/0/u"), std::string::npos);
    EXPECT_NE(error_of(R"({"regions": [{"w": [0.8, 0.2], "photo": "side"}]})").find("/texture/regions/0/w"), std::string::npos);
    EXPECT_NE(error_of(R"({"regions": [{"w": [0.2, 0.8], "photo": "side", "feather": 2}]})").find("/texture/regions/0"),
              std::string::npos);
}

}  // namespace
}  // namespace kao
