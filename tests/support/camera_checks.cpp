// Camera test support: see camera_checks.h.
#include "support/camera_checks.h"
#include "render/film_camera.h"
#include <cmath>

namespace kao::test {

double rendered_vertical_fov_deg(const CameraState& state, const Format& format) {
    const FilmCamera camera(state, format);
    Vec3f o(0.0f), top(0.0f), bottom(0.0f);
    camera.generate_ray(0.5 * format.width, 0, o, top);
    camera.generate_ray(0.5 * format.width, format.height, o, bottom);
    return std::acos(double(top.dot(bottom))) * 180.0 / kPi;
}

}  // namespace kao::test
