// The Cycles comparison scene (tools/src/cycles_scene.h, cycles_meshes.h): a shot's sphere and rect
// lights reach scene.json with kao's values in Blender's world and the power Blender needs for the
// same radiance; distant lights and the sky keep theirs; the Blackman-Harris width has the tent's
// standard deviation; the diced surface and a glTF prop become PLY files with their textures,
// the prop's texels as kao decoded them.
#include "cycles_scene.h"
#include "batch/shot_binding.h"
#include "io/shot_file.h"
#include "support/gltf_scene.h"
#include "support/shot_json.h"
#include <OpenImageIO/imagebuf.h>
#include <gtest/gtest.h>
#include <cmath>
#include <fstream>

namespace kao {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

json lit_shot() {
    json shot = test::minimal_shot();
    shot["lights"] = json::array({
        {{"type", "distant"}, {"direction", {0, 3, 0}}, {"color", {1, 0.5, 0.25}}, {"intensity", 2}, {"angle_deg", 0.5}},
        {{"type", "sphere"}, {"position", {1, 2, 3}}, {"radius", 0.25}, {"color", {1, 1, 0.5}}, {"intensity", 40}, {"samples", 4}},
        // Edges 2 along x and 0.5 along z: u x v points down (-y), the side it lights.
        {{"type", "rect"}, {"center", {0, 2, 1}}, {"edge_u", {2, 0, 0}}, {"edge_v", {0, 0, 0.5}}, {"color", {0.5, 1, 1}},
         {"intensity", 8}},
    });
    return shot;
}

// The shot exported into a fresh folder; its scene.json.
json exported(const Shot& shot, const std::string& name, CyclesExport* summary = nullptr) {
    DecodedPhotos photos;
    const ShotBinding bound = bind_shot(shot, photos);
    const fs::path dir = test::shot_test_folder() / name;
    fs::remove_all(dir);
    const CyclesExport e = export_cycles_scene(shot, 1, bound.shaders.per_surface(), dir.string());
    if (summary) *summary = e;
    std::ifstream in(dir / "scene.json");
    return json::parse(in);
}

void expect_vec(const json& j, const Vec3d& v, const char* what) {
    ASSERT_EQ(j.size(), 3u) << what;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(j[i].get<double>(), v[i], 1e-9) << what << " [" << i << "]";
}

// Column c of scene.json's 4x4 (mathutils rows).
Vec3d column(const json& m, int c) { return Vec3d(m[0][c], m[1][c], m[2][c]); }

TEST(CyclesScene, SphereAndRectLightsWithKaoValuesAndBlenderPower) {
    const json j = exported(load_shot(test::write_shot("cycles_lights", lit_shot())), "cycles_lights");
    const json& l = j.at("lights");

    ASSERT_EQ(l.at("spheres").size(), 1u);
    const json& s = l["spheres"][0];
    expect_vec(s.at("position"), Vec3d(1, -3, 2), "sphere position, Blender's Z up");
    EXPECT_DOUBLE_EQ(s.at("radius").get<double>(), 0.25);
    EXPECT_DOUBLE_EQ(s.at("intensity").get<double>(), 40);
    EXPECT_EQ(s.at("samples").get<int>(), 4);
    expect_vec(s.at("color"), Vec3d(1, 1, 0.5), "sphere colour");
    // Cycles' radiance P / (4 pi^2 r^2) equal to kao's 40.
    EXPECT_NEAR(s.at("blender_power_w").get<double>() / (4 * M_PI * M_PI * 0.25 * 0.25), 40.0, 1e-9);

    ASSERT_EQ(l.at("rects").size(), 1u);
    const json& r = l["rects"][0];
    expect_vec(r.at("center"), Vec3d(0, -1, 2), "rect centre");
    EXPECT_DOUBLE_EQ(r.at("size_x").get<double>(), 2.0);
    EXPECT_DOUBLE_EQ(r.at("size_y").get<double>(), 0.5);
    EXPECT_DOUBLE_EQ(r.at("intensity").get<double>(), 8);
    expect_vec(r.at("color"), Vec3d(0.5, 1, 1), "rect colour");
    // Cycles' radiance P / (4 A) equal to kao's 8 over the 2 x 0.5 rectangle.
    EXPECT_NEAR(r.at("blender_power_w").get<double>(), 4 * 1.0 * 8, 1e-9);
    const json& m = r.at("matrix");
    expect_vec(json{m[0][3], m[1][3], m[2][3]}, Vec3d(0, -1, 2), "rect matrix origin");
    // X along edge_u; the light shines along its -Z: down, as kao's u x v (-y in kao, -z in Blender).
    const Vec3d x = column(m, 0), z = column(m, 2);
    EXPECT_NEAR((x - Vec3d(1, 0, 0)).length(), 0.0, 1e-9);
    EXPECT_NEAR((-z - Vec3d(0, 0, -1)).length(), 0.0, 1e-9);
    EXPECT_NEAR(column(m, 1).length(), 1.0, 1e-9);

    ASSERT_EQ(l.at("distant").size(), 1u);
    expect_vec(l["distant"][0].at("direction"), Vec3d(0, 0, 1), "distant direction (toward the light, up)");
    EXPECT_DOUBLE_EQ(l["distant"][0].at("intensity").get<double>(), 2);
    EXPECT_DOUBLE_EQ(l["distant"][0].at("angle_deg").get<double>(), 0.5);
    EXPECT_TRUE(l.contains("sky"));
}

TEST(CyclesScene, NonSquareRectKeepsItsArea) {
    // Edges 60 degrees apart: the parallelogram's area, as kao samples it, sets the power.
    json shot = lit_shot();
    shot["lights"] = json::array({{{"type", "rect"}, {"center", {0, 2, 0}}, {"edge_u", {1, 0, 0}},
                                   {"edge_v", {0.5, 0, std::sqrt(0.75)}}, {"intensity", 3}}});
    const json r = exported(load_shot(test::write_shot("cycles_skew", shot)), "cycles_skew").at("lights").at("rects")[0];
    const double area = std::sqrt(0.75);
    EXPECT_NEAR(r.at("blender_power_w").get<double>(), 4 * area * 3, 1e-9);
    EXPECT_NEAR(r.at("size_x").get<double>() * r.at("size_y").get<double>(), area, 1e-9);
}

TEST(CyclesScene, FilterWidthHasTheTentsDeviation) {
    // A tent of full width w has sigma w / (2 sqrt 6); Cycles' Blackman-Harris of width W spans
    // 2 W, sigma 0.1385 of that.
    EXPECT_NEAR(2 * 0.138507 * blackman_harris_width_px(2.0), 2.0 / (2 * std::sqrt(6.0)), 1e-6);
    const json j = exported(load_shot(test::write_shot("cycles_filter", lit_shot())), "cycles_filter");
    EXPECT_NEAR(j.at("blackman_harris_width_px").get<double>(), blackman_harris_width_px(2.0), 1e-9);
    EXPECT_DOUBLE_EQ(j.at("filter_width_px").get<double>(), 2.0);
}

TEST(CyclesScene, MeshesAndTexturesAsKaoShadesThem) {
    json shot = lit_shot();
    test::QuadScene q;
    q.png = test::two_column_png({200, 30, 30}, {20, 180, 40});
    q.mag_filter = 9728;  // nearest
    test::quad_gltf(q).write_glb((test::shot_test_folder() / "cycles_quad.glb").string());
    shot["props"] = json::array({{{"gltf", "cycles_quad.glb"}, {"transform", {{"translate", {0, 0, 1}}}}}});
    const Shot s = load_shot(test::write_shot("cycles_meshes", shot));
    CyclesExport summary;
    const json j = exported(s, "cycles_meshes", &summary);
    const fs::path dir = test::shot_test_folder() / "cycles_meshes";

    size_t face_triangles = 0;
    bool prop_seen = false;
    for (const json& m : j.at("meshes")) {
        EXPECT_TRUE(fs::exists(dir / m.at("ply").get<std::string>())) << m.dump();
        const std::string texture = m.at("texture");
        if (!texture.empty()) EXPECT_TRUE(fs::exists(dir / texture)) << m.dump();
        if (m.at("source") == "face") face_triangles += m.at("triangles").get<size_t>();
        if (m.at("source") != "prop") continue;
        prop_seen = true;
        EXPECT_EQ(m.at("part"), "prop");
        EXPECT_TRUE(m.at("nearest").get<bool>());
        EXPECT_EQ(m.at("triangles").get<size_t>(), 2u);
        // The texture as kao decoded it (working space), texel for texel.
        const PropTexture& t = *s.props[0].materials[0].base_color;
        OIIO::ImageBuf buf((dir / texture).string());
        ASSERT_TRUE(buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << buf.geterror();
        ASSERT_EQ(buf.spec().width, t.width);
        ASSERT_EQ(buf.spec().height, t.height);
        std::vector<float> px(size_t(t.width) * size_t(t.height) * 3);
        buf.get_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, px.data());
        for (size_t i = 0; i < px.size(); ++i) EXPECT_NEAR(px[i], t.rgb[i], 2e-3f * std::max(1.0f, t.rgb[i])) << i;
        EXPECT_GT(t.rgb[0], 5 * t.rgb[1]);  // the left column red
    }
    EXPECT_TRUE(prop_seen);
    EXPECT_GT(summary.triangles, 0u);
    EXPECT_EQ(face_triangles, summary.triangles);  // the very triangles kao dices, all of them
}

}  // namespace
}  // namespace kao
