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
    Vec3d eye() const { return transform_point(world_to_camera.inverse(), Vec3d(0.0)); }
};

// Tessellation settings: the target edge length and how much coarser unseen parts may be. The
// defaults are the length rule alone (the glTF export and the tests' meshes); a rendered frame
// uses `for_frame`, which also dices flat and hidden parts coarser.
struct DicingRate {
    double pixels = 1.0;            // target edge length on screen
    double offscreen_scale = 4.0;   // multiplier for curves outside the frame or behind the camera
    int max_segments = 256;         // per curve: a guard against runaway factors near the camera
    // The flatness rule (0: off): a curve or inner grid gets fewer segments than `pixels` asks
    // where its chords stay within `flatness_px` of the surface on screen (tessellate/flatness.h)
    // and the normal, which shading interpolates over a triangle, turns by at most
    // `max_normal_turn` radians per segment.
    double flatness_px = 0;
    double max_normal_turn = 0.2;
    // Patches the camera cannot see (hidden_patches: the far side of the head, behind the lips,
    // outside the frame), and the borders between such patches, are diced at `offscreen_scale`
    // times the rate, tolerance and turn. Shadow and reflection rays still hit them: they stay
    // closed, just coarser.
    bool coarser_hidden = false;

    // The rate of a rendered frame: `pixels` and `offscreen_scale` from the shot's settings, the
    // flatness rule at a quarter of the rate, hidden patches coarser.
    static DicingRate for_frame(double pixels, double offscreen_scale) {
        DicingRate r;
        r.pixels = pixels;
        r.offscreen_scale = offscreen_scale;
        r.flatness_px = 0.25 * pixels;
        r.coarser_hidden = true;
        return r;
    }
};

}  // namespace kao
