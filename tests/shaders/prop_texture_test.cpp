// The prop shader's base-colour texture: glTF texture coordinates ((0, 0) the image's top-left)
// through the sampler's wrap modes, nearest or bilinear between texel centres; the texture
// multiplies the albedo in the shader's reflection.
#include "shaders/prop.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

// 2x1 texels: red (left), green (right).
PropTexture red_green(TextureWrap wrap, bool nearest) {
    PropTexture t;
    t.width = 2;
    t.height = 1;
    t.rgb = {1, 0, 0, 0, 1, 0};
    t.wrap_u = t.wrap_v = wrap;
    t.nearest = nearest;
    return t;
}

TEST(PropTexture, TexelCentresAndBilinearBetweenThem) {
    const PropTexture t = red_green(TextureWrap::ClampToEdge, false);
    EXPECT_EQ(texture_color(t, Vec2f(0.25f, 0.5f)), Vec3f(1, 0, 0));
    EXPECT_EQ(texture_color(t, Vec2f(0.75f, 0.5f)), Vec3f(0, 1, 0));
    EXPECT_EQ(texture_color(t, Vec2f(0.5f, 0.5f)), Vec3f(0.5f, 0.5f, 0));
    EXPECT_EQ(texture_color(t, Vec2f(0.0f, 0.5f)), Vec3f(1, 0, 0)) << "clamped: the edge texel";
    EXPECT_EQ(texture_color(t, Vec2f(-7.0f, 3.0f)), Vec3f(1, 0, 0));
    EXPECT_EQ(texture_color(t, Vec2f(2.5f, 0.5f)), Vec3f(0, 1, 0));
}

TEST(PropTexture, WrapModes) {
    const PropTexture repeat = red_green(TextureWrap::Repeat, false);
    EXPECT_EQ(texture_color(repeat, Vec2f(0.0f, 0.5f)), Vec3f(0.5f, 0.5f, 0)) << "the left edge blends with the right texel";
    EXPECT_EQ(texture_color(repeat, Vec2f(3.25f, 0.5f)), Vec3f(1, 0, 0));
    EXPECT_EQ(texture_color(repeat, Vec2f(-0.25f, 0.5f)), Vec3f(0, 1, 0));
    const PropTexture mirror = red_green(TextureWrap::MirroredRepeat, true);
    EXPECT_EQ(texture_color(mirror, Vec2f(0.25f, 0.5f)), Vec3f(1, 0, 0));
    EXPECT_EQ(texture_color(mirror, Vec2f(1.25f, 0.5f)), Vec3f(0, 1, 0)) << "mirrored: green first";
    EXPECT_EQ(texture_color(mirror, Vec2f(1.75f, 0.5f)), Vec3f(1, 0, 0));
    EXPECT_EQ(texture_color(mirror, Vec2f(-0.25f, 0.5f)), Vec3f(1, 0, 0));
    const PropTexture nearest = red_green(TextureWrap::Repeat, true);
    EXPECT_EQ(texture_color(nearest, Vec2f(0.49f, 0.5f)), Vec3f(1, 0, 0));
    EXPECT_EQ(texture_color(nearest, Vec2f(0.51f, 0.5f)), Vec3f(0, 1, 0));
    EXPECT_EQ(texture_color(nearest, Vec2f(1e9f, 0.5f)), Vec3f(1, 0, 0)) << "far coordinates stay in range";
}

TEST(PropTexture, TheTextureMultipliesTheAlbedo) {
    auto t = std::make_shared<const PropTexture>(red_green(TextureWrap::Repeat, true));
    const PropShader shader(Vec3f(0.5f, 0.25f, 1.0f), SpecularLobe{0.0f, 0.5f}, t);
    ShadingPoint sp;
    sp.p = sp.pref = sp.shadow_origin = Vec3f(0.0f);
    sp.n = sp.ng = sp.nref = Vec3f(0, 0, 1);
    sp.uw = Vec2f(0.75f, 0.5f);
    EXPECT_EQ(shader.albedo(sp), Vec3f(0, 0.25f, 0));
    const Vec3f f = shader.scatter(sp, Vec3f(0, 0, 1), Vec3f(0, 0, 1));
    EXPECT_NEAR(f.y, 0.25f / float(kPi), 1e-7f);
    EXPECT_EQ(f.x, 0.0f);
    EXPECT_EQ(PropShader(Vec3f(0.5f), SpecularLobe{0.0f, 0.5f}).albedo(sp), Vec3f(0.5f)) << "no texture: the albedo";
    // Looked up once per hit (SurfaceShader::look_up), the same colour serves scatter and albedo.
    ShadingPoint looked = sp;
    shader.look_up(looked);
    ASSERT_TRUE(looked.texture.has_value());
    EXPECT_EQ(*looked.texture, Vec3f(0, 0.25f, 0));
    EXPECT_EQ(shader.scatter(looked, Vec3f(0, 0, 1), Vec3f(0, 0, 1)), f);
    looked.texture = Vec3f(1.0f);
    EXPECT_EQ(shader.albedo(looked), Vec3f(1.0f)) << "the looked-up colour, not the texture again";
    ShadingPoint untextured = sp;
    PropShader(Vec3f(0.5f), SpecularLobe{0.0f, 0.5f}).look_up(untextured);
    EXPECT_FALSE(untextured.texture.has_value());
}

}  // namespace
}  // namespace kao
