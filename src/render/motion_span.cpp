// MotionSpan: a hit's screen displacement between the span's ends, per frame.
#include "render/motion_span.h"

namespace kao {

namespace {

// Where the hit's surface point is at end `e` of the span.
Vec3d point_at_end(const MotionSpan& span, const RayScene& scene, const RayHit& hit, const Vec3f& p, int e) {
    if (hit.geometry == RayScene::kPropGeometry) return Vec3d(p);  // props stand still: only the camera moves
    if (hit.geometry == RayScene::kSphereGeometry) {
        const Vec3f centre = scene.sphere_at(hit.element, hit.ray.time).center;
        return Vec3d(p - centre + (*span.spheres[e])[hit.element].center);
    }
    const uint32_t* idx = &scene.mesh().indices[3 * size_t(hit.element)];
    const std::vector<Vec3f>& v = *span.vertices[e];
    const double b0 = 1.0 - double(hit.b1) - double(hit.b2);
    return Vec3d(v[idx[0]]) * b0 + Vec3d(v[idx[1]]) * double(hit.b1) + Vec3d(v[idx[2]]) * double(hit.b2);
}

}  // namespace

MotionSpan MotionSpan::over_steps(const RayScene& scene, const FilmCamera& open, const FilmCamera& close,
                                  double frames) {
    MotionSpan span;
    span.camera[0] = &open;
    span.camera[1] = &close;
    span.vertices[0] = &scene.positions_at_step(0);
    span.vertices[1] = &scene.positions_at_step(scene.mesh_steps() - 1);
    span.spheres[0] = &scene.spheres_at_step(0);
    span.spheres[1] = &scene.spheres_at_step(scene.sphere_steps() - 1);
    span.frames = frames;
    return span;
}

Vec2f motion_of_hit(const MotionSpan& span, const RayScene& scene, const RayHit& hit, const Vec3f& p) {
    Vec2d raster[2];
    for (int e = 0; e < 2; ++e)
        if (!span.camera[e]->project(point_at_end(span, scene, hit, p, e), raster[e])) return Vec2f(0.0f);
    const Vec2d d = (raster[1] - raster[0]) / span.frames;
    return Vec2f(float(d.x), float(-d.y));  // raster y runs down, the AOV's up
}

}  // namespace kao
