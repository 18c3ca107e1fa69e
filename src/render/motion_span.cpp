// MotionSpan: a hit's screen displacement between the span's ends, per frame.
#include "render/motion_span.h"

namespace kao {

namespace {

// Where the hit's surface point is at end `e` of the span.
Vec3d point_at_end(const MotionSpan& span, const RayScene& scene, const RTCRayHit& rh, const Vec3f& p, int e) {
    if (rh.hit.geomID == RayScene::kPropGeometry) return Vec3d(p);  // props stand still: only the camera moves
    if (rh.hit.geomID == RayScene::kSphereGeometry) {
        const Vec3f centre = scene.sphere_at(rh.hit.primID, rh.ray.time).center;
        return Vec3d(p - centre + (*span.spheres[e])[rh.hit.primID].center);
    }
    float b1, b2;
    const uint32_t t = scene.triangle_of_hit(rh.hit.primID, rh.hit.u, rh.hit.v, b1, b2);
    const uint32_t* idx = &scene.mesh().indices[3 * size_t(t)];
    const std::vector<Vec3f>& v = *span.vertices[e];
    const double b0 = 1.0 - double(b1) - double(b2);
    return Vec3d(v[idx[0]]) * b0 + Vec3d(v[idx[1]]) * double(b1) + Vec3d(v[idx[2]]) * double(b2);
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

Vec2f motion_of_hit(const MotionSpan& span, const RayScene& scene, const RTCRayHit& rh, const Vec3f& p) {
    Vec2d raster[2];
    for (int e = 0; e < 2; ++e)
        if (!span.camera[e]->project(point_at_end(span, scene, rh, p, e), raster[e])) return Vec2f(0.0f);
    const Vec2d d = (raster[1] - raster[0]) / span.frames;
    return Vec2f(float(d.x), float(-d.y));  // raster y runs down, the AOV's up
}

}  // namespace kao
