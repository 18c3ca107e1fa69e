// Cycles comparison scene: one frame of a kao shot as Blender's Cycles can render it, for
// tools/bench --vs-cycles. The frame's meshes go to PLY files with their textures
// (cycles_meshes.h: the very triangles kao traces, the eyeballs, the props); camera, lights,
// materials and settings go to DIR/scene.json, which tools/cycles_frame.py turns into a Blender
// scene. Every value is kao's, with Blender's own conversion beside it where the units differ
// (lights_json), so the file says what both renderers get.
#pragma once
#include "render/shader.h"
#include "scene/shot.h"
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace kao {

struct CyclesExport {
    size_t triangles = 0, vertices = 0;  // of the diced network (what kao traces), eyes and props apart
};

// Writes DIR/scene.json and the meshes for `frame` of the shot at its format and samples.
CyclesExport export_cycles_scene(const Shot& shot, int frame, const std::vector<const SurfaceShader*>& shaders,
                                 const std::string& dir);

// The shot's lights as scene.json holds them, in Blender's world (Z up), each with kao's values
// and the Blender light's:
//   distant: a sun whose strength is kao's irradiance (both: W/m^2 on a surface facing it);
//   sphere: a point light of radius r; Cycles 3.x gives it the radiance P / (4 pi^2 r^2) (a disc
//     of radius r facing the shaded point), so its power is 4 pi^2 r^2 times kao's radiance;
//   rect: an area light (rectangle, one-sided, along its -Z); Cycles 3.x gives it the radiance
//     P / (4 A), so its power is 4 A times kao's radiance; its matrix puts X along edge_u, Y
//     along -edge_v and -Z along edge_u x edge_v, the side kao's rect lights; edges that are not
//     square become a rectangle of the same area (edge_u's length by the area over it);
//   environment or sky: the world's background, radiance times intensity.
// (Both conversions measured with Blender 3.4.1: a small light over a white Lambert plane.)
nlohmann::json lights_json(const ShotLights& lights);

// Cycles' Blackman-Harris filter width with the same standard deviation as kao's tent filter of
// `tent_width_px`. The tent's full width w gives sigma = w / (2 sqrt 6); Cycles spreads its
// window over twice the width it is given (its filter table doubles a Blackman-Harris width), and
// the window's sigma is 0.1385 of its span, so W gives 0.277 W. (Checked with Blender 3.4.1 on
// tests/tools/data/cycles_lights.json: the error against kao's frame is least near this width.)
double blackman_harris_width_px(double tent_width_px);

}  // namespace kao
