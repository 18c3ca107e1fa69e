// Skin: photo mode shows the projected photo as emission and reflects nothing; lit mode uses the
// photo as albedo with a wrap that reaches past the terminator further in red than in blue.
#include "shaders/skin.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

std::shared_ptr<const PhotoProjection> flat_photo(const Vec3f& colour) {
    auto img = std::make_shared<Image>();
    img->width = img->height = 4;
    for (int k = 0; k < 16; ++k) img->rgb.insert(img->rgb.end(), {colour.x, colour.y, colour.z});
    PhotoMapping mapping;
    return std::make_shared<PhotoProjection>(ProjectedPhoto{img, {}}, ProjectedPhoto{img, {}}, mapping, Mat4d(),
                                             std::make_shared<const PhotoChoice>(PhotoChoice::everywhere(PhotoSource::Front)));
}

ShadingPoint facing_point() {
    ShadingPoint sp;
    sp.n = sp.ng = sp.nref = Vec3f(0, 0, 1);
    sp.p = sp.pref = Vec3f(0.0f);
    return sp;
}

TEST(Skin, PhotoModeIsThePhotoUnlit) {
    const Vec3f colour(0.6f, 0.4f, 0.3f);
    const SkinShader photo(flat_photo(colour), SkinShader::Mode::Photo);
    const ShadingPoint sp = facing_point();
    EXPECT_EQ(photo.emission(sp, Vec3f(0, 0, 1)), colour);
    EXPECT_EQ(photo.scatter(sp, Vec3f(0, 0, 1), Vec3f(0, 0, 1)), Vec3f(0.0f));
    const SkinShader lit(flat_photo(colour), SkinShader::Mode::Lit);
    EXPECT_EQ(lit.emission(sp, Vec3f(0, 0, 1)), Vec3f(0.0f));
    EXPECT_EQ(lit.albedo(sp), colour);
}

TEST(Skin, LitModeWrapsRedFurtherThanBlue) {
    const SkinShader lit(flat_photo(Vec3f(0.5f)), SkinShader::Mode::Lit);
    const ShadingPoint sp = facing_point();
    const Vec3f wo(0, 0, 1);
    // Head-on: about albedo / pi, plus a little specular.
    const Vec3f head_on = lit.scatter(sp, Vec3f(0, 0, 1), wo);
    EXPECT_NEAR(head_on.y, 0.5f / float(kPi), 0.03f);
    // Just past the terminator (cos = -0.05): Lambert gives nothing, the wrap some red.
    const Vec3f past = lit.scatter(sp, Vec3f(std::sqrt(1 - 0.0025f), 0, -0.05f), wo);
    EXPECT_GT(past.x, 0.02f);
    EXPECT_GT(past.x, 2.0f * past.z);
}

TEST(Skin, ALookedUpPhotoServesEveryCallOnTheHit) {
    // The integrator looks the photo up once per hit; scatter, albedo and emission must read that
    // one value, and give what they gave before it was looked up.
    const Vec3f colour(0.6f, 0.4f, 0.3f);
    const Vec3f wi = Vec3f(0.3f, 0.2f, 1.0f).normalized(), wo(0, 0, 1);
    for (const SkinShader::Mode mode : {SkinShader::Mode::Lit, SkinShader::Mode::Photo}) {
        const SkinShader skin(flat_photo(colour), mode);
        const ShadingPoint plain = facing_point();
        ShadingPoint looked = plain;
        skin.look_up(looked);
        ASSERT_TRUE(looked.texture.has_value());
        EXPECT_EQ(*looked.texture, colour);
        EXPECT_EQ(skin.scatter(looked, wi, wo), skin.scatter(plain, wi, wo));
        EXPECT_EQ(skin.albedo(looked), skin.albedo(plain));
        EXPECT_EQ(skin.emission(looked, wo), skin.emission(plain, wo));
        // And it is the looked-up value they read, not the photo again.
        looked.texture = Vec3f(0.1f, 0.2f, 0.9f);
        EXPECT_EQ(skin.albedo(looked), Vec3f(0.1f, 0.2f, 0.9f));
    }
}

}  // namespace
}  // namespace kao
