// FilmCamera: horizontal-fit pinhole projection from focal length and filmback.
#include "render/film_camera.h"

namespace kao {

FilmCamera::FilmCamera(const CameraState& s, const Format& format)
    : camera_to_world_(s.camera_to_world), world_to_camera_(s.camera_to_world.inverse()),
      format_(format), focal_px_(s.focal_mm / s.filmback_w_mm * format.width), near_(s.near) {
    // Camera space: the film plane at z = -1 spans x = +-width/(2 focal_px); raster y runs down.
    eye_ = to_float(Vec3d(camera_to_world_[3][0], camera_to_world_[3][1], camera_to_world_[3][2]));
    step_x_ = to_float(transform_direction(camera_to_world_, Vec3d(1.0 / focal_px_, 0, 0)));
    step_y_ = to_float(transform_direction(camera_to_world_, Vec3d(0, -1.0 / (focal_px_ * format.pixel_aspect), 0)));
    to_centre_ = to_float(transform_direction(camera_to_world_, Vec3d(0, 0, -1)));
}

void FilmCamera::generate_ray(double x, double y, Vec3f& origin, Vec3f& direction) const {
    origin = eye_;
    direction = (to_centre_ + step_x_ * float(x - 0.5 * format_.width) + step_y_ * float(y - 0.5 * format_.height))
                    .normalized();
}

bool FilmCamera::project(const Vec3d& world, Vec2d& raster) const {
    const Vec3d c = transform_point(world_to_camera_, world);
    if (-c.z <= 0) return false;
    raster.x = 0.5 * format_.width + focal_px_ * c.x / -c.z;
    raster.y = 0.5 * format_.height - focal_px_ * format_.pixel_aspect * c.y / -c.z;
    return true;
}

bool FilmCamera::project_box(const Box3d& box, Imath::Box2d& raster) const {
    raster.makeEmpty();
    if (box.isEmpty()) return true;
    for (int k = 0; k < 8; ++k) {
        const Vec3d corner(k & 1 ? box.max.x : box.min.x, k & 2 ? box.max.y : box.min.y, k & 4 ? box.max.z : box.min.z);
        Vec2d r;
        if (!project(corner, r)) return false;
        raster.extendBy(r);
    }
    return true;
}

// OpenEXR's worldToNDC: a world point times this matrix, divided by w, gives NDC x right and y
// down, (0, 0) at the display window's upper left corner and (1, 1) at its lower right; z is
// discarded (here it holds 1/depth). Row-vector convention, like worldToCamera.
Mat4d FilmCamera::world_to_ndc() const {
    const double sx = focal_px_ / format_.width;
    const double sy = focal_px_ * format_.pixel_aspect / format_.height;
    const Mat4d projection(sx, 0, 0, 0,      //
                           0, -sy, 0, 0,     //
                           -0.5, -0.5, 0, -1,  //
                           0, 0, 1, 0);
    return world_to_camera_ * projection;
}

Mat4d FilmCamera::exr_world_to_camera() const {
    Mat4d flip_z;
    flip_z[2][2] = -1.0;
    return world_to_camera_ * flip_z;
}

DicingCamera FilmCamera::dicing_camera() const {
    DicingCamera d;
    d.world_to_camera = world_to_camera_;
    d.focal_px = focal_px_;
    d.pixel_aspect = format_.pixel_aspect;
    d.width = format_.width;
    d.height = format_.height;
    d.near = near_;
    return d;
}

}  // namespace kao
