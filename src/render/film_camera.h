// FilmCamera: the frame's perspective camera as a film camera (focal length and filmback in mm,
// horizontal fit) placed by a CameraState; makes primary rays and the matrices that describe it.
#pragma once
#include "scene/camera_path.h"
#include "scene/shot.h"
#include "tessellate/dicing_camera.h"

namespace kao {

class FilmCamera {
public:
    FilmCamera(const CameraState& state, const Format& format);

    // World-space ray through raster position (x right, y down, in pixels; pixel centres at +0.5).
    void generate_ray(double x, double y, Vec3f& origin, Vec3f& direction) const;
    // Raster position (x right, y down, pixels) of a world point; false behind the camera.
    bool project(const Vec3d& world, Vec2d& raster) const;
    // The raster rectangle the box's points project into (the hull of its corners' projections:
    // the box is convex); false, and nothing said, when any corner lies behind the camera.
    bool project_box(const Box3d& box, Imath::Box2d& raster) const;
    // Distance along the view axis of a world point (the EXR Z channel's measure).
    double view_depth(const Vec3d& world) const { return -transform_point(world_to_camera_, world).z; }

    const Mat4d& world_to_camera() const { return world_to_camera_; }
    const Mat4d& camera_to_world() const { return camera_to_world_; }
    // OpenEXR's worldToCamera: camera space +z forward (RenderMan's left-handed convention),
    // i.e. world_to_camera() with z negated.
    Mat4d exr_world_to_camera() const;
    // World to normalised device coordinates (see the definition in film_camera.cpp).
    Mat4d world_to_ndc() const;
    DicingCamera dicing_camera() const;
    double focal_px() const { return focal_px_; }

private:
    Mat4d camera_to_world_, world_to_camera_;
    Format format_;
    double focal_px_;
    double near_;
    // Ray generation in float: the eye, and the world-space steps per pixel and to the centre.
    Vec3f eye_, step_x_, step_y_, to_centre_;
};

}  // namespace kao
