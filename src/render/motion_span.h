// MotionSpan: what the motion AOV measures. For the surface point seen through a pixel centre,
// where it is at the span's two ends (the same mesh triangle at the same barycentrics; a point
// on a sphere carried with the sphere's centre; a prop's point where it is) and where each end's
// camera sees it: the raster
// displacement divided by the span's length in frames, i.e. pixels per frame, +x right and +y
// up (Nuke's convention, Film::motion). The span is the shutter (open to close) when the frame
// blurs, else the frame to the next frame, so the vectors match the blur the beauty shows.
#pragma once
#include "render/film_camera.h"
#include "render/ray_scene.h"
#include <vector>

namespace kao {

// A view of data owned elsewhere (the frame's RayScene and cameras), for one render_image call.
struct MotionSpan {
    const FilmCamera* camera[2] = {nullptr, nullptr};
    const std::vector<Vec3f>* vertices[2] = {nullptr, nullptr};    // mesh vertex positions at each end
    const std::vector<RaySphere>* spheres[2] = {nullptr, nullptr};  // the spheres at each end
    double frames = 1;                                              // the span's length

    // The span over `scene`'s own time steps, first to last, seen by the two cameras.
    static MotionSpan over_steps(const RayScene& scene, const FilmCamera& open, const FilmCamera& close,
                                 double frames);
};

// The motion of `hit` (found at its ray's time, at world point `p`): pixels per frame; (0, 0)
// when an end is behind its camera.
Vec2f motion_of_hit(const MotionSpan& span, const RayScene& scene, const RayHit& hit, const Vec3f& p);

}  // namespace kao
