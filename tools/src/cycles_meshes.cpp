// Cycles comparison meshes: PLY files per shading slot and their baked or decoded textures.
#include "cycles_meshes.h"
#include "export/patch_atlas.h"
#include "shaders/eye.h"
#include "shaders/skin.h"
#include "shaders/teeth.h"
#include <OpenImageIO/imageio.h>
#include <tbb/parallel_for.h>
#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>

namespace kao {

namespace {

// A mesh as it goes to a PLY file: Blender's coordinates, texture coordinates with t up the image.
struct PlyMesh {
    std::vector<Vec3f> positions, normals;
    std::vector<Vec2f> st;
    std::vector<uint32_t> indices;
};

void write_ply(const std::string& path, const PlyMesh& m) {
    std::ofstream out(path, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\nelement vertex " << m.positions.size()
        << "\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\n"
           "property float nz\nproperty float s\nproperty float t\nelement face "
        << m.indices.size() / 3 << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (size_t v = 0; v < m.positions.size(); ++v) {
        const Vec3d p = to_blender(Vec3d(m.positions[v])), n = to_blender(Vec3d(m.normals[v]));
        const float f[8] = {float(p.x), float(p.y), float(p.z), float(n.x), float(n.y), float(n.z), m.st[v].x, m.st[v].y};
        out.write(reinterpret_cast<const char*>(f), sizeof f);
    }
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const uint8_t three = 3;
        out.write(reinterpret_cast<const char*>(&three), 1);
        const int32_t idx[3] = {int32_t(m.indices[t]), int32_t(m.indices[t + 1]), int32_t(m.indices[t + 2])};
        out.write(reinterpret_cast<const char*>(idx), sizeof idx);
    }
    if (!out) throw std::runtime_error("cannot write " + path);
}

// A half-float RGB EXR, rows top to bottom.
void write_texture(const std::string& path, int width, int height, const std::vector<float>& rgb) {
    auto out = OIIO::ImageOutput::create(path);
    OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::HALF);
    spec.attribute("compression", "zip");
    if (!out || !out->open(path, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, rgb.data()) || !out->close())
        throw std::runtime_error("cannot write " + path);
}

// The shading point of (u, w) on a network patch, as the integrator makes it for a mesh hit seen
// from `eye` (the reference normal turned toward the viewer, as the integrator turns normals).
ShadingPoint patch_point(const FrameState& state, uint32_t patch, const Vec2f& uw, const Vec3f& eye) {
    ShadingPoint sp;
    const BiquarticPatch& p = state.network->patch(patch);
    sp.p = sp.shadow_origin = to_float(p.evaluate(uw.x, uw.y));
    sp.n = sp.ng = to_float(p.normal(uw.x, uw.y));
    sp.uw = uw;
    sp.patch = patch;
    sp.surface = (*state.patch_surface)[patch];
    sp.pref = sp.p;
    sp.nref = sp.n;
    if (state.reference && patch < state.reference->size()) {
        const BiquarticPatch& ref = (*state.reference)[patch];
        sp.pref = to_float(ref.evaluate(uw.x, uw.y));
        sp.nref = to_float(ref.normal(uw.x, uw.y));
        if (sp.n.dot(eye - sp.p) < 0) sp.nref = -sp.nref;
    }
    return sp;
}

// The atlas for every patch of the network: the largest tiles (up to 64 texels inside the
// gutter) that fit a 4096-texel square.
PatchAtlas network_atlas(size_t patches) {
    int inner = 64;
    while (inner > 2 && PatchAtlas::size_needed(patches, inner) > 4096) --inner;
    return PatchAtlas(patches, PatchAtlas::size_needed(patches, inner));
}

std::vector<float> bake_atlas(const PatchAtlas& atlas, const FrameState& state,
                              const std::vector<const SurfaceShader*>& shaders, const Vec3f& eye) {
    const int n = atlas.size_px();
    std::vector<float> rgb(size_t(n) * size_t(n) * 3, 0.0f);
    tbb::parallel_for(0, n, [&](int y) {
        for (int x = 0; x < n; ++x) {
            uint32_t patch;
            Vec2f uw(0.0f);
            if (!atlas.texel_point(x, y, patch, uw)) continue;
            const ShadingPoint sp = patch_point(state, patch, uw, eye);
            const Vec3f a = shaders[sp.surface]->albedo(sp);
            float* px = &rgb[3 * (size_t(y) * size_t(n) + size_t(x))];
            px[0] = a.x, px[1] = a.y, px[2] = a.z;
        }
    });
    return rgb;
}

// The specular lobe each kind of slot shades with (the looks the shot binding gives them).
SpecularLobe lobe_of(const Shot& shot, uint32_t slot, FramePart part, bool& shadow_catcher) {
    shadow_catcher = false;
    switch (part) {
    case FramePart::Skin: return SkinLook{}.specular;
    case FramePart::Teeth: return TeethLook{}.specular;
    case FramePart::Cavity: return {0.0f, 1.0f};
    case FramePart::Eye: return EyeLook{}.cornea;
    default: break;
    }
    const SurfaceMaterial* m = nullptr;
    if (slot < shot.surfaces.size()) m = &shot.surfaces[slot].material;
    for (size_t p = 0; !m && p < shot.props.size(); ++p)
        for (size_t k = 0; k < shot.props[p].materials.size(); ++k)
            if (prop_slot(shot, p, k) == slot) m = &shot.props[p].materials[k].surface;
    if (!m) return {};
    shadow_catcher = m->shadow_catcher;
    return {float(m->specular), float(m->roughness)};
}

CyclesMesh described(const Shot& shot, uint32_t slot, const std::string& source, const std::string& name) {
    CyclesMesh c;
    c.ply = name + ".ply";
    c.source = source;
    c.slot = slot;
    c.part = part_of_slot(shot, slot);
    const SpecularLobe lobe = lobe_of(shot, slot, c.part, c.shadow_catcher);
    c.f0 = lobe.f0;
    c.roughness = lobe.roughness;
    return c;
}

// The diced network: a file per slot; a vertex per (mesh vertex, patch), at its tile's coordinate.
void network_meshes(const Shot& shot, const FrameState& state, const TriangleMesh& mesh,
                    const std::vector<const SurfaceShader*>& shaders, const Vec3f& eye, const std::string& dir,
                    std::vector<CyclesMesh>& out) {
    if (mesh.triangle_count() == 0) return;
    const PatchAtlas atlas = network_atlas(state.network->size());
    write_texture(dir + "/atlas.exr", atlas.size_px(), atlas.size_px(), bake_atlas(atlas, state, shaders, eye));
    std::map<uint32_t, PlyMesh> per_slot;
    std::map<uint32_t, std::map<std::pair<uint32_t, uint32_t>, uint32_t>> index;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        const uint32_t patch = mesh.triangle_patch[t], slot = (*state.patch_surface)[patch];
        PlyMesh& m = per_slot[slot];
        for (size_t k = 0; k < 3; ++k) {
            const uint32_t v = mesh.indices[3 * t + k];
            const auto [it, fresh] = index[slot].emplace(std::make_pair(v, patch), uint32_t(m.positions.size()));
            if (fresh) {
                m.positions.push_back(mesh.positions[v]);
                m.normals.push_back(mesh.normals[v]);
                const Vec2f uv = atlas.uv(patch, mesh.corner_uw[3 * t + k]);
                m.st.push_back(Vec2f(uv.x, 1.0f - uv.y));
            }
            m.indices.push_back(it->second);
        }
    }
    for (const auto& [slot, m] : per_slot) {
        CyclesMesh c = described(shot, slot, "face", "slot" + std::to_string(slot));
        c.texture = "atlas.exr";
        c.triangles = m.indices.size() / 3;
        c.vertices = m.positions.size();
        write_ply(dir + "/" + c.ply, m);
        out.push_back(c);
    }
}

// An eyeball: a UV sphere about its gaze axis (s: around it, t: from the back pole to the front
// one), its albedo baked by angle from the axis as the eye shader's (u, w) run.
void eye_meshes(const Shot& shot, const FrameState& state, const std::vector<const SurfaceShader*>& shaders,
                const std::string& dir, std::vector<CyclesMesh>& out) {
    constexpr int kRings = 96, kSegments = 192, kTexW = 256, kTexH = 256;
    for (size_t e = 0; e < state.spheres.size(); ++e) {
        const WorldSphere& s = state.spheres[e];
        const Vec3f f = to_float(s.forward).normalized();
        Vec3f side = f.cross(Vec3f(0, 1, 0));
        side = side.length() > 1e-6f ? side.normalized() : f.cross(Vec3f(1, 0, 0)).normalized();
        const Vec3f up = f.cross(side);
        auto direction = [&](double theta, double phi) {
            return f * float(std::cos(theta)) + (side * float(std::cos(phi)) + up * float(std::sin(phi))) * float(std::sin(theta));
        };
        PlyMesh m;
        for (int i = 0; i <= kRings; ++i)
            for (int j = 0; j <= kSegments; ++j) {
                const double theta = kPi * i / kRings, phi = 2 * kPi * j / kSegments - kPi;
                const Vec3f n = direction(theta, phi);
                m.positions.push_back(to_float(s.center) + n * float(s.radius));
                m.normals.push_back(n);
                m.st.push_back(Vec2f(float(j) / kSegments, 1.0f - float(i) / kRings));
            }
        const uint32_t row = kSegments + 1;
        for (uint32_t i = 0; i < uint32_t(kRings); ++i)
            for (uint32_t j = 0; j < uint32_t(kSegments); ++j) {
                const uint32_t a = i * row + j, c = a + row;
                m.indices.insert(m.indices.end(), {a, c, a + 1, a + 1, c, c + 1});
            }
        std::vector<float> rgb(size_t(kTexW) * kTexH * 3);
        for (int y = 0; y < kTexH; ++y)
            for (int x = 0; x < kTexW; ++x) {
                const double theta = kPi * (y + 0.5) / kTexH, phi = 2 * kPi * (x + 0.5) / kTexW - kPi;
                ShadingPoint sp;
                sp.n = sp.ng = sp.nref = direction(theta, phi);
                sp.p = sp.pref = sp.shadow_origin = to_float(s.center) + sp.n * float(s.radius);
                sp.uw = Vec2f(float(theta), float(phi));
                sp.patch = UINT32_MAX;
                sp.surface = s.slot;
                const Vec3f a = shaders[s.slot]->albedo(sp);
                float* px = &rgb[3 * (size_t(y) * kTexW + size_t(x))];
                px[0] = a.x, px[1] = a.y, px[2] = a.z;
            }
        CyclesMesh c = described(shot, s.slot, "eye", "eye" + std::to_string(e));
        c.texture = "eye" + std::to_string(e) + ".exr";
        c.triangles = m.indices.size() / 3;
        c.vertices = m.positions.size();
        write_texture(dir + "/" + c.texture, kTexW, kTexH, rgb);
        write_ply(dir + "/" + c.ply, m);
        out.push_back(c);
    }
}

// The shot's props: a file per material slot, TEXCOORD_0 with t flipped up the image, the
// base-colour texture as decoded.
void prop_meshes(const Shot& shot, const std::string& dir, std::vector<CyclesMesh>& out) {
    for (size_t p = 0; p < shot.props.size(); ++p) {
        const Prop& prop = shot.props[p];
        for (size_t k = 0; k < prop.materials.size(); ++k) {
            const uint32_t slot = prop_slot(shot, p, k);
            PlyMesh m;
            std::map<uint32_t, uint32_t> index;
            for (size_t t = 0; t < prop.mesh.triangle_count(); ++t) {
                if (prop.mesh.triangle_material[t] != k) continue;
                for (size_t c = 0; c < 3; ++c) {
                    const uint32_t v = prop.mesh.indices[3 * t + c];
                    const auto [it, fresh] = index.emplace(v, uint32_t(m.positions.size()));
                    if (fresh) {
                        m.positions.push_back(prop.mesh.positions[v]);
                        m.normals.push_back(prop.mesh.normals[v]);
                        const Vec2f uv = prop.mesh.texcoords.empty() ? Vec2f(0.0f) : prop.mesh.texcoords[v];
                        m.st.push_back(Vec2f(uv.x, 1.0f - uv.y));
                    }
                    m.indices.push_back(it->second);
                }
            }
            if (m.indices.empty()) continue;
            const PropMaterial& mat = prop.materials[k];
            CyclesMesh c = described(shot, slot, "prop", "slot" + std::to_string(slot));
            c.albedo = to_float(mat.surface.albedo);
            if (mat.base_color && mat.base_color->width > 0) {
                c.texture = "slot" + std::to_string(slot) + ".exr";
                c.nearest = mat.base_color->nearest;
                c.clamp_to_edge = mat.base_color->wrap_u == TextureWrap::ClampToEdge;
                write_texture(dir + "/" + c.texture, mat.base_color->width, mat.base_color->height, mat.base_color->rgb);
            }
            c.triangles = m.indices.size() / 3;
            c.vertices = m.positions.size();
            write_ply(dir + "/" + c.ply, m);
            out.push_back(c);
        }
    }
}

}  // namespace

std::vector<CyclesMesh> write_cycles_meshes(const Shot& shot, const FrameState& state, const TriangleMesh& mesh,
                                            const std::vector<const SurfaceShader*>& shaders, const std::string& dir) {
    const Mat4d& c2w = state.camera.camera_to_world;
    const Vec3f eye = to_float(Vec3d(c2w[3][0], c2w[3][1], c2w[3][2]));
    std::vector<CyclesMesh> out;
    network_meshes(shot, state, mesh, shaders, eye, dir, out);
    eye_meshes(shot, state, shaders, dir, out);
    prop_meshes(shot, dir, out);
    return out;
}

}  // namespace kao
