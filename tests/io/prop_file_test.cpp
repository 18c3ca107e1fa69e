// glTF props in shot files: a glTF quad (a parent node turning and moving a scaled child) loads
// with the world positions, normals and UVs of its node chain followed by the shot's transform;
// its material maps onto the prop material and its embedded texture decodes through the colour
// config; overrides replace the mapping; every kind of bad glTF is one InputError at the prop's
// JSON pointer naming the glTF and the place in it.
#include "base/error.h"
#include "io/color_config.h"
#include "io/shot_file.h"
#include "support/gltf_scene.h"
#include "support/shot_json.h"
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace kao {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::array<uint8_t, 3> kDarkRed{200, 30, 30}, kGreen{20, 180, 40};

// A shot with the one prop `prop` (its gltf relative to the shot folder) and no surfaces.
json prop_shot(const json& prop) {
    json shot = test::minimal_shot();
    shot.erase("surfaces");
    shot["props"] = json::array({prop});
    return shot;
}

// The quad written into the shot folder as `name`.glb; its file name.
std::string write_quad(const std::string& name, const test::QuadScene& q) {
    const std::string file = name + ".glb";
    test::quad_gltf(q).write_glb((test::shot_test_folder() / file).string());
    return file;
}

void expect_near(const Vec3f& a, const Vec3f& b, const char* what) {
    EXPECT_NEAR(a.x, b.x, 1e-5f) << what;
    EXPECT_NEAR(a.y, b.y, 1e-5f) << what;
    EXPECT_NEAR(a.z, b.z, 1e-5f) << what;
}

// sRGB texel values as the default config makes them scene-linear.
Vec3f linear_of(const std::array<uint8_t, 3>& srgb, const std::string& space) {
    std::vector<float> rgb = {srgb[0] / 255.0f, srgb[1] / 255.0f, srgb[2] / 255.0f};
    ColorConfig::default_config().to_working(rgb, space, "");
    return Vec3f(rgb[0], rgb[1], rgb[2]);
}

TEST(GltfProp, TheShotTransformComesAfterTheNodeHierarchy) {
    test::QuadScene q;
    const double h = std::sqrt(0.5);
    q.parent_translation = {10, 0, 0};
    q.parent_rotation = {0, 0, h, h};  // 90 degrees about +Z: x toward y
    q.child_scale = 2;
    const std::string file = write_quad("hierarchy", q);
    // Rotate 90 degrees about +Y (z toward x), then move 5 along +z.
    const Shot shot = load_shot(test::write_shot(
        "hierarchy", prop_shot({{"gltf", file}, {"transform", {{"rotate_deg", {0, 90, 0}}, {"translate", {0, 0, 5}}}}})));
    ASSERT_EQ(shot.props.size(), 1u);
    const PropMesh& m = shot.props[0].mesh;
    ASSERT_EQ(m.positions.size(), 4u);
    // Bottom-right (0.5, -0.5, 0): scaled (1, -1, 0), turned about z (1, 1, 0), moved (11, 1, 0);
    // then the shot: turned about y (0, 1, -11), moved (0, 1, -6).
    expect_near(m.positions[1], Vec3f(0, 1, -6), "bottom-right");
    expect_near(m.positions[3], Vec3f(0, -1, -4), "top-left: (-1, 1, 0), (-1, -1, 0), (9, -1, 0); (0, -1, -9)");
    for (const Vec3f& n : m.normals) expect_near(n, Vec3f(1, 0, 0), "+z through both rotations");
    ASSERT_EQ(m.texcoords.size(), 4u);
    EXPECT_EQ(m.texcoords[2], Vec2f(1, 0));
    EXPECT_EQ(m.texcoords[0], Vec2f(0, 1));
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    EXPECT_EQ(m.triangle_material, (std::vector<uint32_t>{0, 0}));
    EXPECT_EQ(shot.props[0].file, (test::shot_test_folder() / file).string());
}

TEST(GltfProp, AMatrixTransformIsGltfsColumnMajorOrder) {
    const std::string file = write_quad("matrix", test::QuadScene{});
    // glTF's column-major node matrix, translation in elements 12..14: the same 16 numbers.
    const Shot shot = load_shot(test::write_shot(
        "matrix", prop_shot({{"gltf", file},
                              {"transform", {{"matrix", {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1}}}}})));
    expect_near(shot.props[0].mesh.positions[2], Vec3f(2, 3, 3), "(0.5, 0.5, 0) * 2 + (1, 2, 3)");
}

TEST(GltfProp, MaterialAndEmbeddedTextureMapOntoThePropMaterial) {
    test::QuadScene q;
    q.png = test::two_column_png(kDarkRed, kGreen);
    q.base_color_factor = {0.5, 0.8, 1.0, 1.0};
    q.roughness = 0.7;
    q.mag_filter = 9728;  // NEAREST
    const std::string file = write_quad("material", q);
    const Shot shot = load_shot(test::write_shot("material", prop_shot({{"gltf", file}})));
    ASSERT_EQ(shot.props[0].materials.size(), 1u);
    const PropMaterial& m = shot.props[0].materials[0];
    EXPECT_EQ(m.name, "quad");
    EXPECT_NEAR(m.surface.albedo.x, 0.5, 1e-12);
    EXPECT_NEAR(m.surface.albedo.y, 0.8, 1e-12);
    EXPECT_NEAR(m.surface.specular, 0.04, 1e-12);  // a dielectric's f0
    EXPECT_NEAR(m.surface.roughness, 0.7, 1e-12);
    EXPECT_FALSE(m.surface.shadow_catcher);
    ASSERT_TRUE(m.base_color);
    const PropTexture& t = *m.base_color;
    ASSERT_EQ(t.width, 2);
    ASSERT_EQ(t.height, 2);
    EXPECT_TRUE(t.nearest);
    EXPECT_EQ(t.wrap_u, TextureWrap::Repeat);
    // Converted from the default texture space (the config's texture_paint role, sRGB).
    const Vec3f red = linear_of(kDarkRed, "sRGB - Texture"), green = linear_of(kGreen, "sRGB - Texture");
    EXPECT_NEAR(red.x, 0.578f, 0.002f);  // sRGB 200/255, decoded
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(t.rgb[size_t(c)], red[c], 1e-6f);          // texel (0, 0)
        EXPECT_NEAR(t.rgb[size_t(3 + c)], green[c], 1e-6f);    // texel (1, 0)
        EXPECT_NEAR(t.rgb[size_t(9 + c)], green[c], 1e-6f);    // texel (1, 1)
    }
}

TEST(GltfProp, TheTexturesColourSpaceIsTheShots) {
    test::QuadScene q;
    q.png = test::two_column_png(kDarkRed, kGreen);
    const std::string file = write_quad("raw_texture", q);
    const Shot shot = load_shot(test::write_shot("raw_texture", prop_shot({{"gltf", file}, {"color_space", "raw"}})));
    EXPECT_NEAR(shot.props[0].materials[0].base_color->rgb[0], 200 / 255.0f, 1e-6f);
    const std::string e = test::load_error("bad_space", prop_shot({{"gltf", file}, {"color_space", "sRGBB"}}),
                                           "/props/0/color_space");
    EXPECT_NE(e.find("no colour space \"sRGBB\""), std::string::npos) << e;
}

TEST(GltfProp, AnEmbeddedJpegDecodesFromMemory) {
    test::QuadScene q;
    q.png = test::image_bytes("jpg", 8, 8, std::vector<uint8_t>(8 * 8 * 3, 128));
    q.mime_type = "image/jpeg";
    const std::string file = write_quad("jpeg", q);
    const Shot shot = load_shot(test::write_shot("jpeg", prop_shot({{"gltf", file}, {"color_space", "raw"}})));
    const PropTexture& t = *shot.props[0].materials[0].base_color;
    ASSERT_EQ(t.width, 8);
    EXPECT_NEAR(t.rgb[3 * 27 + 1], 128 / 255.0f, 2 / 255.0f);  // a flat grey survives JPEG
}

TEST(GltfProp, MetallicIsApproximatedAndOverridesReplaceTheMapping) {
    test::QuadScene q;
    q.png = test::two_column_png(kDarkRed, kGreen);
    q.base_color_factor = {1.0, 0.5, 0.0, 1.0};
    q.metallic = 1.0;
    q.roughness = 0.2;
    const std::string file = write_quad("metal", q);
    const PropMaterial metal = load_shot(test::write_shot("metal", prop_shot({{"gltf", file}}))).props[0].materials[0];
    EXPECT_EQ(metal.surface.albedo, Vec3d(0, 0, 0));
    EXPECT_NEAR(metal.surface.specular, 0.2126 + 0.7152 * 0.5, 1e-12);  // the factor's luminance
    const PropMaterial over =
        load_shot(test::write_shot("override", prop_shot({{"gltf", file},
                                                          {"material",
                                                           {{"albedo", {0.3, 0.3, 0.3}},
                                                            {"roughness", 0.9},
                                                            {"shadow_catcher", true}}}})))
            .props[0]
            .materials[0];
    EXPECT_EQ(over.surface.albedo, Vec3d(0.3, 0.3, 0.3));
    EXPECT_FALSE(over.base_color) << "an albedo override replaces the texture too";
    EXPECT_NEAR(over.surface.roughness, 0.9, 1e-12);
    EXPECT_NEAR(over.surface.specular, metal.surface.specular, 1e-12) << "not overridden";
    EXPECT_TRUE(over.surface.shadow_catcher);
    const std::string e = test::load_error("bad_override", prop_shot({{"gltf", file}, {"material", {{"albedo", {2, 0, 0}}}}}),
                                           "/props/0/material/albedo/0");
    EXPECT_FALSE(e.empty());
}

TEST(GltfProp, PropSlotsFollowTheEyeballsAndArePropParts) {
    const std::string file = write_quad("slots", test::QuadScene{});
    json shot = prop_shot({{"gltf", file}});
    shot["props"].push_back({{"gltf", file}});
    shot["surfaces"] = test::minimal_shot()["surfaces"];
    const Shot s = load_shot(test::write_shot("slots", shot));
    EXPECT_EQ(prop_slot(s, 0, 0), 1u);
    EXPECT_EQ(prop_slot(s, 1, 0), 2u);
    EXPECT_EQ(part_of_slot(s, 2), FramePart::Prop);
    EXPECT_EQ(part_of_slot(s, 3), FramePart::None);
    const PropMesh all = combined_prop_mesh(s);
    EXPECT_EQ(all.triangle_material, (std::vector<uint32_t>{1, 1, 2, 2}));
    // The second quad's triangles after the first's 4 vertices.
    EXPECT_EQ(std::vector<uint32_t>(all.indices.begin() + 6, all.indices.end()), (std::vector<uint32_t>{4, 5, 6, 4, 6, 7}));
}

// --- bad input: one InputError at the prop's pointer naming the glTF and the place in it ------

// The message of loading a shot whose prop is `file`: at /props/0/gltf, naming the glTF's path.
std::string gltf_error(const std::string& name, const std::string& file) {
    const std::string e = test::load_error(name, prop_shot({{"gltf", file}}), "/props/0/gltf");
    EXPECT_NE(e.find((test::shot_test_folder() / file).string()), std::string::npos) << e;
    return e;
}

TEST(GltfPropErrors, ATruncatedGlb) {
    test::QuadScene q;
    q.png = test::two_column_png(kDarkRed, kGreen);
    test::quad_gltf(q).write_glb((test::shot_test_folder() / "whole.glb").string());
    std::ifstream in(test::shot_test_folder() / "whole.glb", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(test::shot_test_folder() / "cut.glb", std::ios::binary) << bytes.substr(0, bytes.size() - 40);
    const std::string e = gltf_error("cut", "cut.glb");
    EXPECT_NE(e.find("truncated GLB: the header declares " + std::to_string(bytes.size()) + " bytes, the file has " +
                     std::to_string(bytes.size() - 40)),
              std::string::npos)
        << e;
}

TEST(GltfPropErrors, AMissingExternalBuffer) {
    const fs::path folder = test::shot_test_folder();
    test::quad_gltf(test::QuadScene{}).write_gltf((folder / "nobin.gltf").string(), "nobin.bin");
    ASSERT_TRUE(fs::remove(folder / "nobin.bin"));
    const std::string e = gltf_error("nobin", "nobin.gltf");
    EXPECT_NE(e.find("nobin.bin"), std::string::npos) << e;
}

TEST(GltfPropErrors, AMissingTextureImage) {
    test::QuadScene q;
    q.image_uri = "gone.png";
    test::quad_gltf(q).write_gltf((test::shot_test_folder() / "notex.gltf").string(), "notex.bin");
    const std::string e = gltf_error("notex", "notex.gltf");
    EXPECT_NE(e.find("/images/0/uri: missing texture image: cannot read " + (test::shot_test_folder() / "gone.png").string() +
                     " (no such file)"),
              std::string::npos)
        << e;
}

TEST(GltfPropErrors, AnExternalTextureImageLoads) {
    const fs::path folder = test::shot_test_folder();
    const std::vector<unsigned char> png = test::two_column_png(kDarkRed, kGreen);
    std::ofstream(folder / "beside.png", std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    test::QuadScene q;
    q.image_uri = "beside.png";
    test::quad_gltf(q).write_gltf((folder / "beside.gltf").string(), "beside.bin");
    const Shot shot = load_shot(test::write_shot("beside", prop_shot({{"gltf", "beside.gltf"}, {"color_space", "raw"}})));
    ASSERT_TRUE(shot.props[0].materials[0].base_color);
    EXPECT_NEAR(shot.props[0].materials[0].base_color->rgb[4], 180 / 255.0f, 1e-6f);
}

TEST(GltfPropErrors, ACorruptEmbeddedImage) {
    test::QuadScene q;
    q.png = test::two_column_png(kDarkRed, kGreen);
    q.png.resize(20);  // the signature and part of the header
    const std::string e = gltf_error("badpng", write_quad("badpng", q));
    EXPECT_NE(e.find("/images/0: cannot read the image"), std::string::npos) << e;
}

TEST(GltfPropErrors, AnUnsupportedRequiredExtension) {
    test::GltfBuilder b = test::quad_gltf(test::QuadScene{});
    b.doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    b.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    b.write_glb((test::shot_test_folder() / "draco.glb").string());
    const std::string e = gltf_error("draco", "draco.glb");
    EXPECT_NE(e.find("/extensionsRequired/0: the file requires the extension \"KHR_draco_mesh_compression\", which kao "
                     "does not support"),
              std::string::npos)
        << e;
}

TEST(GltfPropErrors, ANonTrianglePrimitive) {
    test::GltfBuilder b = test::quad_gltf(test::QuadScene{});
    b.doc["meshes"][0]["primitives"][0]["mode"] = 1;  // LINES
    b.write_glb((test::shot_test_folder() / "lines.glb").string());
    const std::string e = gltf_error("lines", "lines.glb");
    EXPECT_NE(e.find("/meshes/0/primitives/0/mode: expected 4 (TRIANGLES), got 1 (LINES): kao reads triangle lists only"),
              std::string::npos)
        << e;
}

TEST(GltfPropErrors, ABadEntry) {
    EXPECT_NE(test::load_error("no_gltf", prop_shot({{"transform", {{"scale", 2}}}}), "/props/0").find("\"gltf\""),
              std::string::npos);
    EXPECT_NE(test::load_error("typo", prop_shot({{"gltf", "x.glb"}, {"materal", {}}}), "/props/0/materal").find("material"),
              std::string::npos);
    const std::string e = gltf_error("absent", "absent.glb");
    EXPECT_NE(e.find("cannot read the glTF file"), std::string::npos) << e;
}

}  // namespace
}  // namespace kao
