// The face export: the faces' geometry, morph targets, baked atlas, eyes, camera, lights and
// animation assembled with GltfBuilder (export/face_export.h says what and why).
#include "export/face_export.h"
#include "base/error.h"
#include "io/color_config.h"
#include "export/gltf_builder.h"
#include "export/patch_atlas.h"
#include "io/png_output.h"
#include "io/preview_output.h"
#include "batch/shot_binding.h"
#include "render/film_camera.h"
#include "scene/capture_take.h"
#include "tessellate/dice.h"
#include <Imath/ImathMatrixAlgo.h>
#include <tbb/parallel_for.h>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace kao {

namespace tg = tinygltf;

Shot posed_faces(const Shot& shot, const std::map<std::string, double>& weights) {
    Shot posed = shot;
    posed.surfaces.clear();
    posed.props.clear();  // the export holds the faces alone
    for (FaceInstance& face : posed.faces) {
        if (!face.animation) continue;
        auto a = std::make_shared<FaceAnimation>();
        a->expressions = face.animation->expressions;
        for (const auto& [name, weight] : weights)
            if (a->expressions.count(name)) a->channels.push_back({name, {{0.0, weight, KeyInterpolation::Hold}}});
        face.animation = a;
    }
    return posed;
}

namespace {

std::vector<int> frames_of(const Shot& shot, const FaceExportOptions& options) {
    if (!options.frames.empty()) return options.frames;
    std::vector<int> frames;
    for (int f = shot.frame_start; f <= shot.frame_end; ++f) frames.push_back(f);
    return frames;
}

}  // namespace

FaceExportGeometry face_export_geometry(const Shot& shot, const FaceExportOptions& options) {
    FaceExportGeometry g;
    g.neutral = build_world_surfaces(posed_faces(shot, {}));
    const FilmCamera camera(shot.camera.at(frames_of(shot, options).front()), shot.format);
    DicingRate rate;
    rate.pixels = options.dicing_rate_px;
    rate.offscreen_scale = shot.settings.offscreen_dicing_scale;
    g.mesh = dice(*g.neutral.network, camera.dicing_camera(), rate);
    std::set<std::string> names;
    for (const FaceInstance& f : shot.faces)
        if (f.animation && !f.shown)
            for (const auto& [name, e] : f.animation->expressions) names.insert(name);
    g.targets.assign(names.begin(), names.end());
    for (const std::string& name : g.targets)
        g.on_target.push_back(vertices_on(g.mesh, *build_world_surfaces(posed_faces(shot, {{name, 1.0}})).network));
    return g;
}

namespace {

// ---------------------------------------------------------------------------------------------
// Textures

// Scene-linear RGB to 8-bit sRGB-encoded PNG bytes through the config's sRGB display (the
// un-tone-mapped view): glTF base colour textures are sRGB-encoded.
std::vector<unsigned char> png_bytes(std::vector<float> rgb, int width, int height, const ColorConfig& color) {
    const PreviewSettings display;  // sRGB, Standard
    color.to_display(rgb, display.display, display.view, "the glTF export's textures");
    std::vector<unsigned char> px(rgb.size());
    for (size_t i = 0; i < rgb.size(); ++i)
        px[i] = static_cast<unsigned char>(std::lround(std::clamp(rgb[i], 0.0f, 1.0f) * 255.0f));
    return encode_png(px, width, height, PngPacking::Small, "a texture of the glTF export");
}

// The shading point of (u, w) on a patch, as the integrator makes it for a mesh hit.
ShadingPoint patch_point(const WorldSurfaces& w, uint32_t patch, const Vec2f& uw) {
    ShadingPoint sp;
    const BiquarticPatch& p = w.network->patch(patch);
    const BiquarticPatch& ref = (*w.reference)[patch];
    sp.p = sp.shadow_origin = Vec3f(p.evaluate(uw.x, uw.y));
    sp.n = sp.ng = Vec3f(p.normal(uw.x, uw.y));
    sp.pref = Vec3f(ref.evaluate(uw.x, uw.y));
    sp.nref = Vec3f(ref.normal(uw.x, uw.y));
    sp.uw = uw;
    sp.patch = patch;
    sp.surface = (*w.patch_surface)[patch];
    return sp;
}

// Every texel of the atlas: the albedo of the patch it shows (black outside the tiles).
std::vector<float> bake_atlas(const PatchAtlas& atlas, const std::vector<uint32_t>& tile_patch,
                              const WorldSurfaces& w, const std::vector<const SurfaceShader*>& shaders) {
    const int n = atlas.size_px();
    std::vector<float> rgb(size_t(n) * size_t(n) * 3, 0.0f);
    tbb::parallel_for(0, n, [&](int y) {
        for (int x = 0; x < n; ++x) {
            uint32_t tile;
            Vec2f uw(0.0f);
            if (!atlas.texel_point(x, y, tile, uw)) continue;
            const ShadingPoint sp = patch_point(w, tile_patch[tile], uw);
            const Vec3f a = shaders[sp.surface]->albedo(sp);
            float* px = &rgb[3 * (size_t(y) * size_t(n) + size_t(x))];
            px[0] = a.x, px[1] = a.y, px[2] = a.z;
        }
    });
    return rgb;
}

int add_textured_material(GltfBuilder& b, const std::vector<unsigned char>& png, const std::string& name,
                          double roughness) {
    tg::Model& m = b.model();
    tg::Texture tex;
    tex.source = b.add_png(png, name);
    m.textures.push_back(tex);
    tg::Material mat;
    mat.name = name;
    mat.pbrMetallicRoughness.baseColorTexture.index = int(m.textures.size() - 1);
    mat.pbrMetallicRoughness.metallicFactor = 0.0;
    mat.pbrMetallicRoughness.roughnessFactor = roughness;
    m.materials.push_back(mat);
    return int(m.materials.size() - 1);
}

// ---------------------------------------------------------------------------------------------
// Face meshes: the diced mesh split by shading slot, a vertex per (mesh vertex, patch) so each
// carries its own patch's atlas coordinate.

struct PartMesh {
    std::vector<Vec3f> positions, normals;
    std::vector<Vec2f> uv;
    std::vector<uint32_t> indices;
    std::vector<uint32_t> source;  // the mesh vertex of each vertex
};

std::map<uint32_t, PartMesh> split_by_slot(const TriangleMesh& mesh, const std::vector<uint32_t>& patch_slot,
                                           const std::vector<uint32_t>& patch_tile,
                                           const std::vector<PatchAtlas>& atlas_of_patch_face,
                                           const std::vector<uint32_t>& patch_face) {
    std::map<uint32_t, PartMesh> parts;
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> index;  // (vertex, patch) -> vertex of its part
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        const uint32_t patch = mesh.triangle_patch[t];
        PartMesh& part = parts[patch_slot[patch]];
        for (int c = 0; c < 3; ++c) {
            const uint32_t v = mesh.indices[3 * t + size_t(c)];
            const auto [it, added] = index.emplace(std::make_pair(v, patch), uint32_t(part.positions.size()));
            if (added) {
                part.positions.push_back(mesh.positions[v]);
                part.normals.push_back(mesh.normals[v].normalized());
                part.uv.push_back(atlas_of_patch_face[patch_face[patch]].uv(patch_tile[patch], mesh.corner_uw[3 * t + size_t(c)]));
                part.source.push_back(v);
            }
            part.indices.push_back(it->second);
        }
    }
    return parts;
}

// The morph targets' names as ARKit-aware tools read them: an ARKit library expression
// ("arkit/jawOpen") by its ARKit name alone, every other expression by its library name.
tg::Value target_names(const std::vector<std::string>& names) {
    tg::Value::Array a;
    for (const std::string& n : names) a.emplace_back(without_arkit_folder(n));
    tg::Value::Object o;
    o["targetNames"] = tg::Value(a);
    return tg::Value(o);
}

// A triangle primitive of the part's positions, normals and texture coordinates.
tg::Primitive textured_triangles(GltfBuilder& b, const PartMesh& part, int material) {
    tg::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.material = material;
    prim.indices = b.add_indices(part.indices);
    prim.attributes["POSITION"] = b.add_vec3(part.positions, true);
    prim.attributes["NORMAL"] = b.add_vec3(part.normals, false);
    prim.attributes["TEXCOORD_0"] = b.add_vec2(part.uv);
    return prim;
}

int add_part_mesh(GltfBuilder& b, const PartMesh& part, int material, const FaceExportGeometry& g,
                  const std::vector<double>& first_weights, const std::string& name) {
    tg::Primitive prim = textured_triangles(b, part, material);
    for (const MeshVertices& on : g.on_target) {
        std::vector<Vec3f> dp(part.source.size()), dn(part.source.size());
        for (size_t i = 0; i < part.source.size(); ++i) {
            const uint32_t v = part.source[i];
            dp[i] = on.positions[v] - g.mesh.positions[v];
            dn[i] = on.normals[v].normalized() - g.mesh.normals[v].normalized();
        }
        prim.targets.push_back({{"POSITION", b.add_vec3(dp, true)}, {"NORMAL", b.add_vec3(dn, false)}});
    }
    tg::Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(prim);
    if (!g.targets.empty()) {
        mesh.weights = first_weights;  // a viewer without the animation shows the first frame
        mesh.extras = target_names(g.targets);
    }
    b.model().meshes.push_back(mesh);
    return int(b.model().meshes.size() - 1);
}

int add_node(GltfBuilder& b, tg::Node node) {
    b.model().nodes.push_back(std::move(node));
    return int(b.model().nodes.size() - 1);
}

// ---------------------------------------------------------------------------------------------
// Eyes: UV spheres about the gaze axis, the iris baked in a latitude-longitude texture (v: the
// angle from the axis, u: around it), as the eye shader's own coordinates run.

struct EyeFrame {
    Vec3f forward, side, up;
};
EyeFrame eye_frame(const WorldSphere& s) {
    const Vec3f f = Vec3f(s.forward).normalized();
    const Vec3f side = f.cross(Vec3f(0, 1, 0)).normalized();
    return {f, side, f.cross(side)};
}

int add_eye_mesh(GltfBuilder& b, const WorldSphere& s, int rings, int material, const std::string& name) {
    const EyeFrame e = eye_frame(s);
    const int segments = 2 * rings;
    PartMesh m;
    for (int i = 0; i <= rings; ++i) {
        const double theta = kPi * i / rings;
        for (int j = 0; j <= segments; ++j) {
            const double phi = 2 * kPi * j / segments - kPi;
            const Vec3f n = e.forward * float(std::cos(theta)) +
                            (e.side * float(std::cos(phi)) + e.up * float(std::sin(phi))) * float(std::sin(theta));
            m.positions.push_back(n * float(s.radius));  // about the eye's node, at its centre
            m.normals.push_back(n);
            m.uv.push_back(Vec2f(float(j) / float(segments), float(i) / float(rings)));
        }
    }
    const uint32_t row = uint32_t(segments + 1);
    for (uint32_t i = 0; i < uint32_t(rings); ++i)
        for (uint32_t j = 0; j < uint32_t(segments); ++j) {
            const uint32_t a = i * row + j, c = a + row;
            // Counter-clockwise seen from outside.
            m.indices.insert(m.indices.end(), {a, c, a + 1, a + 1, c, c + 1});
        }
    tg::Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(textured_triangles(b, m, material));
    b.model().meshes.push_back(mesh);
    return int(b.model().meshes.size() - 1);
}

std::vector<float> bake_eye(const WorldSphere& s, const SurfaceShader& shader, int width, int height) {
    const EyeFrame e = eye_frame(s);
    std::vector<float> rgb(size_t(width) * size_t(height) * 3);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const double theta = kPi * (y + 0.5) / height, phi = 2 * kPi * (x + 0.5) / width - kPi;
            ShadingPoint sp;
            sp.n = sp.ng = sp.nref = e.forward * float(std::cos(theta)) +
                                     (e.side * float(std::cos(phi)) + e.up * float(std::sin(phi))) * float(std::sin(theta));
            sp.p = sp.pref = sp.shadow_origin = Vec3f(s.center) + sp.n * float(s.radius);
            sp.uw = Vec2f(float(theta), float(phi));
            sp.patch = UINT32_MAX;
            sp.surface = s.slot;
            const Vec3f a = shader.albedo(sp);
            float* px = &rgb[3 * (size_t(y) * size_t(width) + size_t(x))];
            px[0] = a.x, px[1] = a.y, px[2] = a.z;
        }
    return rgb;
}

// ---------------------------------------------------------------------------------------------
// Camera, lights, animation

// A rigid camera-to-world (Imath row vectors) as glTF translation and rotation [x, y, z, w].
void rigid_trs(const Mat4d& m, std::vector<double>& t, std::vector<double>& r) {
    t = {m[3][0], m[3][1], m[3][2]};
    const Imath::Quatd q = Imath::extractQuat(m);
    r = {q.v.x, q.v.y, q.v.z, q.r};
}

// The glTF camera of a kao film camera: yfov from the horizontal fit (tan(yfov / 2) is the
// horizontal half-width over the focal length, over the frame's aspect).
tg::Camera gltf_camera(const CameraState& c, const Format& format) {
    const double aspect = format.width * format.pixel_aspect / format.height;
    tg::Camera cam;
    cam.type = "perspective";
    cam.name = "shot camera";
    cam.perspective.aspectRatio = aspect;
    cam.perspective.yfov = 2 * std::atan(0.5 * c.filmback_w_mm / c.focal_mm / aspect);
    cam.perspective.znear = std::max(1e-4, c.near);
    cam.perspective.zfar = 1e5;  // kao's camera has no far plane; tinygltf would write 0
    return cam;
}

tg::Value light_ref(int light) {
    tg::Value::Object o;
    o["light"] = tg::Value(light);
    return tg::Value(o);
}

// A node whose -Z points along `travel` (a glTF directional light shines down its -Z).
tg::Node aimed_node(const Vec3d& travel, const std::string& name) {
    const Vec3d back = -travel.normalized();
    const Vec3d helper = std::abs(back.y) < 0.99 ? Vec3d(0, 1, 0) : Vec3d(1, 0, 0);
    const Vec3d x = helper.cross(back).normalized(), y = back.cross(x);
    Mat4d m;
    for (int k = 0; k < 3; ++k) m[0][k] = x[k], m[1][k] = y[k], m[2][k] = back[k];
    tg::Node n;
    n.name = name;
    std::vector<double> t;
    rigid_trs(m, t, n.rotation);
    return n;
}

tg::Light punctual(const std::string& name, const char* type, const Vec3d& color, double intensity) {
    tg::Light l;
    l.name = name;
    l.type = type;
    l.color = {color.x, color.y, color.z};
    l.intensity = intensity;
    return l;
}

void add_lights(GltfBuilder& b, const ShotLights& lights, std::vector<int>& roots) {
    tg::Model& m = b.model();
    const auto add = [&](tg::Light l, tg::Node node) {
        m.lights.push_back(std::move(l));
        node.extensions["KHR_lights_punctual"] = light_ref(int(m.lights.size() - 1));
        roots.push_back(add_node(b, std::move(node)));
        b.use_extension("KHR_lights_punctual");
    };
    for (size_t i = 0; i < lights.distant.size(); ++i) {
        const DistantLight& d = lights.distant[i];
        // kao's intensity is the irradiance facing the light: lux in glTF's terms.
        const tg::Light l = punctual("distant " + std::to_string(i), "directional", d.color, d.intensity);
        add(l, aimed_node(-d.direction, l.name));
    }
    for (size_t i = 0; i < lights.spheres.size(); ++i) {
        const SphereLight& s = lights.spheres[i];
        // Radiance over the disc it shows: the intensity of a point.
        const tg::Light l = punctual("sphere " + std::to_string(i), "point", s.color, s.intensity * kPi * s.radius * s.radius);
        tg::Node n;
        n.name = l.name;
        n.translation = {s.position.x, s.position.y, s.position.z};
        add(l, n);
    }
}

// Each eyeball's turn at every frame, as glTF rotations [x, y, z, w] of its node: the shortest arc
// from its neutral gaze to the frame's (the face rebuilt at the frame, gaze and expression eye
// angles included); the iris is round about the gaze axis, so the arc is all the texture needs.
std::vector<std::vector<float>> eye_turns(const Shot& shot, const std::vector<WorldSphere>& neutral,
                                          const std::vector<int>& frames) {
    std::vector<std::vector<float>> turns(neutral.size());
    Shot animated = shot;
    animated.surfaces.clear();
    animated.props.clear();
    for (int f : frames) {
        const std::vector<WorldSphere> now = build_world_surfaces(animated, f).spheres;
        for (size_t e = 0; e < neutral.size(); ++e) {
            Imath::Quatd q;
            q.setRotation(neutral[e].forward.normalized(), now[e].forward.normalized());
            turns[e].insert(turns[e].end(), {float(q.v.x), float(q.v.y), float(q.v.z), float(q.r)});
        }
    }
    return turns;
}

void add_channel(tg::Animation& a, int node, const std::string& path, int input, int output) {
    tg::AnimationSampler s;
    s.input = input;
    s.output = output;
    s.interpolation = "LINEAR";
    a.samplers.push_back(s);
    tg::AnimationChannel c;
    c.sampler = int(a.samplers.size() - 1);
    c.target_node = node;
    c.target_path = path;
    a.channels.push_back(c);
}

// The shot's weight of each target at a frame: the largest over its faces (every face's meshes
// share the target list).
std::vector<double> target_weights(const Shot& shot, const std::vector<std::string>& targets, int frame) {
    std::map<std::string, double> w;
    for (const FaceInstance& face : shot.faces)
        if (face.animation && !face.shown)
            for (const auto& [name, value] : face.animation->weights_at(frame)) w[name] = std::max(w[name], value);
    std::vector<double> out;
    for (const std::string& name : targets) out.push_back(w.count(name) ? w[name] : 0.0);
    return out;
}

}  // namespace

FaceExportSummary write_face_gltf(const Shot& shot, const FaceExportOptions& options, const std::string& path,
                                  DecodedPhotos& photos) {
    const std::vector<int> frames = frames_of(shot, options);
    const FaceExportGeometry g = face_export_geometry(shot, options);
    Shot neutral_shot = posed_faces(shot, {});
    neutral_shot.lights = {};  // the bake reads the shaders' albedo alone: no environment image to decode
    const ShotBinding bound = bind_shot(neutral_shot, photos);
    const std::vector<const SurfaceShader*> shaders = bound.shaders.per_surface();
    const ColorConfig& color = *bound.color;
    const std::vector<uint32_t>& patch_slot = *g.neutral.patch_surface;
    GltfBuilder b;
    FaceExportSummary summary;
    summary.triangles = g.mesh.triangle_count();
    summary.morph_targets = g.targets.size();
    summary.frames = frames.size();

    // Each face's patches, their tiles in its atlas, and the atlas baked.
    std::vector<uint32_t> patch_face(patch_slot.size()), patch_tile(patch_slot.size());
    std::vector<std::vector<uint32_t>> tile_patch(shot.faces.size());
    for (uint32_t p = 0; p < patch_slot.size(); ++p) {
        patch_face[p] = uint32_t(face_part_at(patch_slot[p]).face);  // posed_faces has no other surfaces
        patch_tile[p] = uint32_t(tile_patch[patch_face[p]].size());
        tile_patch[patch_face[p]].push_back(p);
    }
    std::vector<PatchAtlas> atlases;
    std::vector<int> face_material;
    for (size_t f = 0; f < shot.faces.size(); ++f) {
        const int needed = PatchAtlas::size_needed(tile_patch[f].size(), 2);
        if (options.texture_px < needed)
            throw InputError("--texture-size", "", "the face \"" + shot.faces[f].id + "\" has " +
                                                       std::to_string(tile_patch[f].size()) + " patches: its atlas needs at least " +
                                                       std::to_string(needed) + " px, got " + std::to_string(options.texture_px));
        atlases.emplace_back(tile_patch[f].size(), options.texture_px);
        const std::vector<float> rgb = bake_atlas(atlases.back(), tile_patch[f], g.neutral, shaders);
        face_material.push_back(add_textured_material(
            b, png_bytes(rgb, options.texture_px, options.texture_px, color), shot.faces[f].id + " skin", 0.55));
    }

    std::vector<int> roots, morph_nodes, eye_nodes;
    for (const auto& [slot, part] : split_by_slot(g.mesh, patch_slot, patch_tile, atlases, patch_face)) {
        const FacePartSlot at = face_part_at(slot);  // posed_faces has no other surfaces
        const size_t face = at.face;
        const std::string name = shot.faces[face].id + " " + face_part_name(at.part);
        tg::Node node;
        node.name = name;
        node.mesh = add_part_mesh(b, part, face_material[face], g, target_weights(shot, g.targets, frames.front()), name);
        summary.vertices += part.positions.size();
        roots.push_back(add_node(b, node));
        if (!g.targets.empty()) morph_nodes.push_back(roots.back());
    }
    for (const WorldSphere& s : g.neutral.spheres) {
        constexpr int kEyeW = 512, kEyeH = 256;
        const std::string name = "eye " + std::to_string(&s - g.neutral.spheres.data());
        const int mat = add_textured_material(b, png_bytes(bake_eye(s, *shaders[s.slot], kEyeW, kEyeH), kEyeW, kEyeH, color),
                                              name, 0.12);
        tg::Node node;
        node.name = name;
        node.mesh = add_eye_mesh(b, s, options.eye_rings, mat, name);
        node.translation = {s.center.x, s.center.y, s.center.z};
        roots.push_back(add_node(b, node));
        eye_nodes.push_back(roots.back());
    }

    // The camera node, posed at the first frame, and the animation over the frames.
    b.model().cameras.push_back(gltf_camera(shot.camera.at(frames.front()), shot.format));
    tg::Node cam;
    cam.name = "shot camera";
    cam.camera = 0;
    rigid_trs(shot.camera.at(frames.front()).camera_to_world, cam.translation, cam.rotation);
    const int camera_node = add_node(b, cam);
    roots.push_back(camera_node);
    add_lights(b, shot.lights, roots);

    if (frames.size() > 1) {
        std::vector<float> times, translations, rotations, weights;
        std::vector<Vec3f> t3;
        for (int f : frames) {
            times.push_back(float(shot.rate.seconds(f - frames.front())));
            std::vector<double> t, r;
            rigid_trs(shot.camera.at(f).camera_to_world, t, r);
            t3.emplace_back(float(t[0]), float(t[1]), float(t[2]));
            rotations.insert(rotations.end(), r.begin(), r.end());
            for (double w : target_weights(shot, g.targets, f)) weights.push_back(float(w));
        }
        tg::Animation a;
        a.name = "shot";
        const int input = b.add_scalars(times, true);
        add_channel(a, camera_node, "translation", input, b.add_vec3(t3, false, 0));
        add_channel(a, camera_node, "rotation", input, b.add_vec4(rotations));
        if (!g.targets.empty()) {
            const int output = b.add_scalars(weights, false);
            for (int node : morph_nodes) add_channel(a, node, "weights", input, output);
        }
        if (has_animation(shot)) {
            const std::vector<std::vector<float>> turns = eye_turns(shot, g.neutral.spheres, frames);
            for (size_t e = 0; e < eye_nodes.size(); ++e) add_channel(a, eye_nodes[e], "rotation", input, b.add_vec4(turns[e]));
        }
        b.model().animations.push_back(a);
    }
    tg::Scene scene;
    scene.name = shot.path;
    scene.nodes = roots;
    b.model().scenes.push_back(scene);
    b.model().defaultScene = 0;
    b.write_glb(path);
    return summary;
}

}  // namespace kao
