// DicingCamera: what tessellation needs to know of the frame's camera, as a small value type so
// tessellate/ stays below render/: world-to-camera placement, pinhole projection in pixels, frame.
#pragma once
#include "base/math.h"

namespace kao {

struct DicingCamera {
    Mat4d world_to_camera;     // camera looks down -Z
    double focal_px = 1000;    // pixels per unit of X/(-Z), horizontal
    double pixel_aspect = 1;   // pixel width / height: vertical pixels per unit = focal_px * aspect
    int width = 1920, height = 1080;
    double near = 1e-3;

    // Raster position (x right, y down, pixels) and depth of a world point; false behind the camera.
    bool project(const Vec3d& world, Vec2d& raster, double& depth) const {
        const Vec3d c = transform_point(world_to_camera, world);
        depth = -c.z;
        if (depth <= near) return false;
        raster.x = 0.5 * width + focal_px * c.x / depth;
        raster.y = 0.5 * height - focal_px * pixel_aspect * c.y / depth;
        return true;
    }
    double distance(const Vec3d& world) const {
        return transform_point(world_to_camera, world).length();
    }
};

// Tessellation settings: the target edge length and how much coarser unseen parts may be.
struct DicingRate {
    double pixels = 1.0;            // target edge length on screen
    double offscreen_scale = 4.0;   // multiplier for curves outside the frame or behind the camera
    int max_segments = 256;         // per curve: a guard against runaway factors near the camera
};

}  // namespace kao
