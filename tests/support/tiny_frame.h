// Test support for the render tests: a small frame seen by a 35 mm camera looking down -Z with
// things kFrameDepth in front of it, flat squares to put there (one of them moving), the frame
// rendered with its motion AOV, and a shot whose camera slides sideways over the origin (shared
// by the motion blur and prop geometry tests).
#pragma once
#include "image/film.h"
#include "render/film_camera.h"
#include "render/motion_span.h"
#include "render/ray_scene.h"
#include "render/shader.h"
#include "scene/shot.h"
#include "surface/biquartic_patch.h"
#include "surface/patch_network.h"
#include <vector>

namespace kao::test {

constexpr int kFrameWidth = 96, kFrameHeight = 48;
constexpr double kFrameDepth = 4;

// kFrameWidth x kFrameHeight, square pixels.
Format tiny_format();
// Pixels per world unit at kFrameDepth (35 mm lens on a 36 mm filmback, horizontal fit).
double px_per_unit();
// The camera at `eye` looking down -Z: a 35 mm lens on a 36 mm filmback.
CameraState camera_at(const Vec3d& eye);
// A flat square of side `side` facing +z, centred on `c`.
BiquarticPatch flat_square(const Vec3d& c, double side);
// The motion tests' moving mesh: a square of side 0.8 centred on (-1, 0, -kFrameDepth), left of
// the middle of camera_at(origin)'s frame, shifted right by `shift_px` screen pixels.
PatchNetwork left_square_at(double shift_px);

// `scene` rendered through `camera` in tiny_format with the motion AOV: `samples` per pixel, the
// pixel-centre rays at the middle of the shutter (frame time 0.5), over `span` (null: nothing
// moves).
Film render_with_motion_aov(const RayScene& scene, const FilmCamera& camera,
                            const std::vector<const SurfaceShader*>& shaders, int samples, const MotionSpan* span);

// Frames 0..20 in tiny_format, nothing in them yet: a camera kFrameDepth in front of z = 0 looking
// at it slides right `px_per_frame` screen pixels per frame (at z = 0), over the origin at frame 10.
Shot sliding_camera_shot(double px_per_frame);

}  // namespace kao::test
