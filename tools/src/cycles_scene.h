// Cycles comparison scene: one frame of a kao shot as Blender's Cycles can render it, for
// tools/bench --vs-cycles. The frame's tessellated mesh (the very triangles kao traces) goes to a
// binary PLY with per-vertex normals and albedo (each shader's albedo at the vertex, sRGB bytes,
// as Blender's PLY importer reads colours); eyeballs, camera, lights and settings go to a JSON
// file that tools/cycles_frame.py turns into a Blender scene. Coordinates are converted from
// kao's Y-up world to Blender's Z-up one: (x, y, z) -> (x, -z, y).
#pragma once
#include "render/shader.h"
#include "scene/shot.h"
#include <string>
#include <vector>

namespace kao {

struct CyclesExport {
    size_t triangles = 0, vertices = 0;
};

// Writes DIR/mesh.ply and DIR/scene.json for `frame` of the shot at its format and samples.
CyclesExport export_cycles_scene(const Shot& shot, int frame, const std::vector<const SurfaceShader*>& shaders,
                                 const std::string& dir);

}  // namespace kao
