// Cycles comparison meshes: one frame's geometry as Blender reads it, one binary PLY per shading
// slot (positions, normals, texture coordinates), each with the albedo texture its slot shades
// with, for tools/cycles_frame.py. The diced face and surface mesh (the very triangles kao traces)
// carries a patch atlas: the shaders' albedo baked per patch at (u, w), so the projected photos
// reach Cycles at texel detail rather than as vertex colours; its vertices are split per patch so
// each keeps its own tile's coordinate. Eyeballs become UV spheres about their gaze axis with
// their iris baked by angle (the eye shader's own coordinates); props keep their TEXCOORD_0 and
// their base-colour texture, written as it was decoded (scene-linear working space). Textures are
// half-float EXRs in the working space (Rec.709 linear, Blender's own "Linear").
// Coordinates are Blender's: (x, y, z) -> (x, -z, y).
#pragma once
#include "render/shader.h"
#include "scene/shot.h"
#include "tessellate/triangle_mesh.h"
#include <cstdint>
#include <string>
#include <vector>

namespace kao {

// One mesh file and what tools/cycles_frame.py makes its material from.
struct CyclesMesh {
    std::string ply;      // file name inside the export folder
    std::string texture;  // its albedo texture (file name), "" for a plain albedo
    std::string source;   // "face" (the diced network), "eye" or "prop"
    FramePart part = FramePart::None;
    uint32_t slot = 0;
    Vec3f albedo{1.0f};   // multiplies the texture (the texture's own colour when 1)
    float f0 = 0.0f, roughness = 0.5f;  // the specular lobe (f0 0: Lambert)
    bool shadow_catcher = false;
    bool nearest = false;        // the texture's filter
    bool clamp_to_edge = false;  // else repeat
    size_t triangles = 0, vertices = 0;
};

// Kao world (Y up) to Blender world (Z up).
inline Vec3d to_blender(const Vec3d& p) { return Vec3d(p.x, -p.z, p.y); }

// Writes the frame's meshes and textures into `dir`: the diced `mesh` of `state`'s network (a
// file per slot, sharing one baked atlas), the eyeballs of `state` and the shot's props.
std::vector<CyclesMesh> write_cycles_meshes(const Shot& shot, const FrameState& state, const TriangleMesh& mesh,
                                            const std::vector<const SurfaceShader*>& shaders, const std::string& dir);

}  // namespace kao
