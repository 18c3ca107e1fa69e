// Cycles comparison scene: the frame evaluated and diced exactly as FrameRenderer does it, then
// written for Blender.
#include "cycles_scene.h"
#include "render/film_camera.h"
#include "render/frame_renderer.h"
#include "tessellate/dice.h"
#include <nlohmann/json.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace kao {

namespace {

// kao world (Y up) to Blender world (Z up).
Vec3d to_blender(const Vec3d& p) { return Vec3d(p.x, -p.z, p.y); }

nlohmann::json vec(const Vec3d& v) { return {v.x, v.y, v.z}; }

uint8_t srgb_byte(float linear) {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
    return uint8_t(std::lround(s * 255.0f));
}

// The camera's matrix in Blender's world, rows of the column-vector matrix (mathutils order).
nlohmann::json blender_camera_matrix(const Mat4d& camera_to_world) {
    // Imath's row-vector matrix: rows 0-2 are the camera's x, y, z axes, row 3 its position.
    const Vec3d x = to_blender(Vec3d(camera_to_world[0][0], camera_to_world[0][1], camera_to_world[0][2]));
    const Vec3d y = to_blender(Vec3d(camera_to_world[1][0], camera_to_world[1][1], camera_to_world[1][2]));
    const Vec3d z = to_blender(Vec3d(camera_to_world[2][0], camera_to_world[2][1], camera_to_world[2][2]));
    const Vec3d t = to_blender(Vec3d(camera_to_world[3][0], camera_to_world[3][1], camera_to_world[3][2]));
    return {{x.x, y.x, z.x, t.x}, {x.y, y.y, z.y, t.y}, {x.z, y.z, z.z, t.z}, {0, 0, 0, 1}};
}

void write_ply(const std::string& path, const TriangleMesh& mesh, const std::vector<Vec3f>& albedo) {
    std::ofstream out(path, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\nelement vertex " << mesh.positions.size()
        << "\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\n"
           "property float nz\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nelement face "
        << mesh.triangle_count() << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        const Vec3d p = to_blender(Vec3d(mesh.positions[v])), n = to_blender(Vec3d(mesh.normals[v]));
        const float f[6] = {float(p.x), float(p.y), float(p.z), float(n.x), float(n.y), float(n.z)};
        out.write(reinterpret_cast<const char*>(f), sizeof f);
        const uint8_t c[3] = {srgb_byte(albedo[v].x), srgb_byte(albedo[v].y), srgb_byte(albedo[v].z)};
        out.write(reinterpret_cast<const char*>(c), 3);
    }
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        const uint8_t three = 3;
        out.write(reinterpret_cast<const char*>(&three), 1);
        const int32_t idx[3] = {int32_t(mesh.indices[3 * t]), int32_t(mesh.indices[3 * t + 1]), int32_t(mesh.indices[3 * t + 2])};
        out.write(reinterpret_cast<const char*>(idx), sizeof idx);
    }
    if (!out) throw std::runtime_error("cannot write " + path);
}

nlohmann::json lights_json(const ShotLights& l) {
    nlohmann::json j = {{"distant", nlohmann::json::array()}};
    for (const DistantLight& d : l.distant)
        j["distant"].push_back({{"direction", vec(to_blender(d.direction.normalized()))}, {"color", vec(d.color)},
                                {"intensity", d.intensity}, {"angle_deg", d.angle_deg}});
    j["sky"] = {{"color", vec(l.sky.color)}, {"intensity", l.sky.intensity}};
    if (l.environment)
        j["environment"] = {{"image", std::filesystem::absolute(l.environment->image).string()},
                            {"intensity", l.environment->intensity}, {"rotation_deg", l.environment->rotation_deg},
                            // cycles_frame.py's Mapping node is of type Point: it turns the lookup,
                            // so the image turns the other way (render/environment_emitter.h).
                            {"blender_rotation_deg", -l.environment->rotation_deg}};
    return j;
}

}  // namespace

CyclesExport export_cycles_scene(const Shot& shot, int frame, const std::vector<const SurfaceShader*>& shaders,
                                 const std::string& dir) {
    std::filesystem::create_directories(dir);
    const FrameState state = evaluate(shot, build_world_surfaces(shot, frame), frame);
    const FilmCamera camera(state.camera, shot.format);
    const TriangleMesh mesh = dice(*state.network, camera.dicing_camera(), frame_dicing_rate(shot.settings));

    // Each vertex's albedo: its corners' shader albedos (patch, (u, w), reference point), averaged
    // over the triangles that share it.
    std::vector<Vec3f> albedo(mesh.positions.size(), Vec3f(0.0f));
    std::vector<int> corners(mesh.positions.size(), 0);
    const Mat4d& c2w = state.camera.camera_to_world;
    const Vec3f eye = to_float(Vec3d(c2w[3][0], c2w[3][1], c2w[3][2]));
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const uint32_t v = mesh.indices[3 * t + size_t(k)];
            ShadingPoint sp;
            sp.p = mesh.positions[v];
            sp.n = sp.ng = mesh.normals[v];
            sp.uw = mesh.corner_uw[3 * t + size_t(k)];
            sp.patch = mesh.triangle_patch[t];
            sp.surface = (*state.patch_surface)[sp.patch];
            sp.pref = sp.p;
            sp.nref = sp.n;
            if (state.reference && sp.patch < state.reference->size()) {
                const BiquarticPatch& ref = (*state.reference)[sp.patch];
                sp.pref = to_float(ref.evaluate(sp.uw.x, sp.uw.y));
                sp.nref = to_float(ref.normal(sp.uw.x, sp.uw.y));
                // The integrator turns normals toward the viewer; so does the export.
                if (sp.n.dot(eye - sp.p) < 0) sp.nref = -sp.nref;
            }
            albedo[v] += shaders[sp.surface]->albedo(sp);
            ++corners[v];
        }
    }
    for (size_t v = 0; v < albedo.size(); ++v)
        if (corners[v]) albedo[v] /= float(corners[v]);
    write_ply(dir + "/mesh.ply", mesh, albedo);

    nlohmann::json j;
    j["width"] = shot.format.width;
    j["height"] = shot.format.height;
    j["samples"] = shot.settings.samples;
    j["filter_width_px"] = shot.settings.filter_width_px;
    j["camera"] = {{"matrix", blender_camera_matrix(state.camera.camera_to_world)}, {"focal_mm", state.camera.focal_mm},
                   {"sensor_width_mm", state.camera.filmback_w_mm}};
    j["eyes"] = nlohmann::json::array();
    for (const WorldSphere& s : state.spheres)
        j["eyes"].push_back({{"center", vec(to_blender(s.center))}, {"radius", s.radius}});
    j["lights"] = lights_json(shot.lights);
    std::ofstream(dir + "/scene.json") << j.dump(1);
    return {mesh.triangle_count(), mesh.positions.size()};
}

}  // namespace kao
