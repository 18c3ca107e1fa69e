// ShutterCamera: the film camera over a frame's shutter, for camera motion blur. It holds the
// camera at each of the shutter's time steps (Shutter) and makes a ray at any time between them
// by interpolating the rays of the two neighbouring steps' cameras through the same raster
// position: origin and direction linearly (the direction renormalised). That is exact for a
// camera that only translates; a turn or zoom between two steps is approximated (a 15 degree
// turn between steps bends the ray's path by at most about 0.02 degrees; more steps for faster
// pans). With a single camera it is that camera, ray for ray.
#pragma once
#include "render/film_camera.h"
#include <vector>

namespace kao {

class ShutterCamera {
public:
    // A camera that does not move over the shutter (or no blur): every ray from `frame`.
    explicit ShutterCamera(const FilmCamera& frame) : frame_(frame), steps_{frame} {}
    // The camera at the frame's own time and at each time step from open to close (2 or more).
    ShutterCamera(const FilmCamera& frame, std::vector<FilmCamera> steps);

    // World-space ray through raster position (x, y) at ray time `time` (0 open .. 1 close).
    void generate_ray(double x, double y, float time, Vec3f& origin, Vec3f& direction) const;
    // The camera at the frame's own time (the EXR header's camera; the pixel-centre rays').
    const FilmCamera& at_frame() const { return frame_; }
    size_t steps() const { return steps_.size(); }
    const FilmCamera& at_step(size_t k) const { return steps_[k]; }

private:
    FilmCamera frame_;
    std::vector<FilmCamera> steps_;
};

}  // namespace kao
