// ShutterCamera: rays at a time between the shutter's step cameras.
#include "render/shutter_camera.h"
#include "base/error.h"
#include "render/shutter.h"

namespace kao {

ShutterCamera::ShutterCamera(const FilmCamera& frame, std::vector<FilmCamera> steps)
    : frame_(frame), steps_(std::move(steps)) {
    if (steps_.size() < 2) throw RenderError("ShutterCamera: a moving camera needs 2 or more time steps");
}

void ShutterCamera::generate_ray(double x, double y, float time, Vec3f& origin, Vec3f& direction) const {
    if (steps_.size() == 1) return steps_[0].generate_ray(x, y, origin, direction);
    const TimeSegment s = time_segment(time, steps_.size());
    Vec3f o0, d0, o1, d1;
    steps_[s.step].generate_ray(x, y, o0, d0);
    steps_[s.step + 1].generate_ray(x, y, o1, d1);
    origin = o0 * (1.0f - s.t) + o1 * s.t;
    direction = (d0 * (1.0f - s.t) + d1 * s.t).normalized();
}

}  // namespace kao
