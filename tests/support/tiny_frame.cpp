// Render test support: see tiny_frame.h.
#include "support/tiny_frame.h"
#include "render/integrator.h"

namespace kao::test {

Format tiny_format() {
    Format f;
    f.width = kFrameWidth;
    f.height = kFrameHeight;
    return f;
}

double px_per_unit() { return 35.0 / 36.0 * kFrameWidth / kFrameDepth; }

CameraState camera_at(const Vec3d& eye) {
    CameraState c;
    c.camera_to_world = look_at_matrix(eye, eye - Vec3d(0, 0, 1), 0);
    c.focal_mm = 35;
    c.filmback_w_mm = 36;
    return c;
}

BiquarticPatch flat_square(const Vec3d& c, double side) {
    BiquarticPatch p;
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) p.cp(i, j) = c + Vec3d((i / 4.0 - 0.5) * side, (j / 4.0 - 0.5) * side, 0);
    return p;
}

PatchNetwork left_square_at(double shift_px) {
    return PatchNetwork({flat_square(Vec3d(-1.0 + shift_px / px_per_unit(), 0, -kFrameDepth), 0.8)});
}

Film render_with_motion_aov(const RayScene& scene, const FilmCamera& camera,
                            const std::vector<const SurfaceShader*>& shaders, int samples, const MotionSpan* span) {
    IntegratorSettings settings;
    settings.samples = samples;
    settings.frame_time = 0.5f;
    AovSelection aovs;
    aovs.motion = true;
    Film film = make_film(tiny_format(), 0, aovs);
    render_image(scene, ShutterCamera(camera), shaders, {}, settings, film, nullptr, span);
    return film;
}

Shot sliding_camera_shot(double px_per_frame) {
    Shot shot;
    shot.format = tiny_format();
    shot.frame_start = 0;
    shot.frame_end = 20;
    const double step = px_per_frame / px_per_unit();
    std::vector<CameraKey> keys(2);
    for (int k = 0; k < 2; ++k) {
        keys[k].frame = 20 * k;
        keys[k].position = Vec3d((20 * k - 10) * step, 0, kFrameDepth);
        keys[k].look_at = Vec3d((20 * k - 10) * step, 0, 0);
    }
    shot.camera = CameraPath(keys, CameraPath::Aim::LookAt, 36, 24);
    return shot;
}

}  // namespace kao::test
