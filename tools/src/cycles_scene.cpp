// Cycles comparison scene: the frame evaluated and diced exactly as FrameRenderer does it, then
// written for Blender.
#include "cycles_scene.h"
#include "cycles_meshes.h"
#include "render/film_camera.h"
#include "render/frame_renderer.h"
#include "tessellate/dice.h"
#include <cmath>
#include <filesystem>
#include <fstream>

namespace kao {

namespace {

nlohmann::json vec(const Vec3d& v) { return {v.x, v.y, v.z}; }

// A column-vector matrix (mathutils' row order) with these axes and origin, Blender world.
nlohmann::json blender_matrix(const Vec3d& x, const Vec3d& y, const Vec3d& z, const Vec3d& t) {
    return {{x.x, y.x, z.x, t.x}, {x.y, y.y, z.y, t.y}, {x.z, y.z, z.z, t.z}, {0, 0, 0, 1}};
}

// The camera's matrix in Blender's world.
nlohmann::json blender_camera_matrix(const Mat4d& c2w) {
    // Imath's row-vector matrix: rows 0-2 are the camera's x, y, z axes, row 3 its position.
    auto row = [&](int r) { return to_blender(Vec3d(c2w[r][0], c2w[r][1], c2w[r][2])); };
    return blender_matrix(row(0), row(1), row(2), row(3));
}

nlohmann::json mesh_json(const CyclesMesh& m) {
    static const char* kParts[] = {"none", "skin", "eye", "teeth", "cavity", "prop"};
    return {{"ply", m.ply}, {"texture", m.texture}, {"source", m.source}, {"part", kParts[int(m.part)]},
            {"slot", m.slot}, {"albedo", vec(Vec3d(m.albedo))}, {"f0", m.f0}, {"roughness", m.roughness},
            {"shadow_catcher", m.shadow_catcher}, {"nearest", m.nearest}, {"clamp_to_edge", m.clamp_to_edge},
            {"triangles", m.triangles}, {"vertices", m.vertices}};
}

}  // namespace

double blackman_harris_width_px(double tent_width_px) {
    return tent_width_px / (2.0 * std::sqrt(6.0)) / (2.0 * 0.138507);
}

nlohmann::json lights_json(const ShotLights& l) {
    nlohmann::json j = {{"distant", nlohmann::json::array()}, {"spheres", nlohmann::json::array()},
                        {"rects", nlohmann::json::array()}};
    for (const DistantLight& d : l.distant)
        j["distant"].push_back({{"direction", vec(to_blender(d.direction.normalized()))}, {"color", vec(d.color)},
                                {"intensity", d.intensity}, {"angle_deg", d.angle_deg}, {"samples", d.samples}});
    for (const SphereLight& s : l.spheres)
        j["spheres"].push_back({{"position", vec(to_blender(s.position))}, {"radius", s.radius}, {"color", vec(s.color)},
                                {"intensity", s.intensity}, {"samples", s.samples},
                                {"blender_power_w", 4.0 * kPi * kPi * s.radius * s.radius * s.intensity}});
    for (const RectLight& r : l.rects) {
        const Vec3d u = to_blender(r.edge_u), v = to_blender(r.edge_v);
        const Vec3d x = u.normalized(), z = -u.cross(v).normalized(), y = z.cross(x);
        // Cycles' rectangles are square-cornered: edge_u's length by the height that keeps kao's area.
        const double size_x = r.edge_u.length(), size_y = r.edge_u.cross(r.edge_v).length() / size_x;
        j["rects"].push_back({{"center", vec(to_blender(r.center))}, {"edge_u", vec(u)}, {"edge_v", vec(v)},
                              {"color", vec(r.color)}, {"intensity", r.intensity}, {"samples", r.samples},
                              {"size_x", size_x}, {"size_y", size_y},
                              {"matrix", blender_matrix(x, y, z, to_blender(r.center))},
                              {"blender_power_w", 4.0 * r.edge_u.cross(r.edge_v).length() * r.intensity}});
    }
    j["sky"] = {{"color", vec(l.sky.color)}, {"intensity", l.sky.intensity}, {"visible", l.sky.visible}};
    if (l.environment)
        j["environment"] = {{"image", std::filesystem::absolute(l.environment->image).string()},
                            {"color_space", l.environment->color_space},
                            {"intensity", l.environment->intensity}, {"rotation_deg", l.environment->rotation_deg},
                            {"visible", l.environment->visible}, {"samples", l.environment->samples},
                            // cycles_frame.py's Mapping node is of type Point: it turns the lookup,
                            // so the image turns the other way (render/environment_emitter.h).
                            {"blender_rotation_deg", -l.environment->rotation_deg}};
    return j;
}

CyclesExport export_cycles_scene(const Shot& shot, int frame, const std::vector<const SurfaceShader*>& shaders,
                                 const std::string& dir) {
    std::filesystem::create_directories(dir);
    const FrameState state = evaluate(shot, build_world_surfaces(shot, frame), frame);
    const FilmCamera camera(state.camera, shot.format);
    const TriangleMesh mesh = dice(*state.network, camera.dicing_camera(), frame_dicing_rate(shot.settings));
    const std::vector<CyclesMesh> meshes = write_cycles_meshes(shot, state, mesh, shaders, dir);

    nlohmann::json j;
    j["width"] = shot.format.width;
    j["height"] = shot.format.height;
    j["samples"] = shot.settings.samples;
    j["filter_width_px"] = shot.settings.filter_width_px;
    j["blackman_harris_width_px"] = blackman_harris_width_px(shot.settings.filter_width_px);
    j["camera"] = {{"matrix", blender_camera_matrix(state.camera.camera_to_world)}, {"focal_mm", state.camera.focal_mm},
                   {"sensor_width_mm", state.camera.filmback_w_mm}};
    j["meshes"] = nlohmann::json::array();
    for (const CyclesMesh& m : meshes) j["meshes"].push_back(mesh_json(m));
    j["lights"] = lights_json(shot.lights);
    std::ofstream(dir + "/scene.json") << j.dump(1);
    return {mesh.triangle_count(), mesh.positions.size()};
}

}  // namespace kao
