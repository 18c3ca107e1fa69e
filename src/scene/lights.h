// Lights as a shot file describes them: plain values in world space, read by io/shot_file and
// turned into render/ lights (sampling code) by batch/light_binding. Every light has its own sample
// count: the number of shadow rays it gets per camera sample.
#pragma once
#include "base/math.h"
#include <optional>
#include <string>
#include <vector>

namespace kao {

// A distant light (the sun, a key from far away): parallel light from a cone of directions.
struct DistantLight {
    Vec3d direction{0.3, 1.0, 0.5};  // toward the light, world space
    Vec3d color{1, 1, 1};
    double intensity = 3.0;          // irradiance on a surface facing the light
    double angle_deg = 0.0;          // the cone's full angular diameter: 0 hard, the sun 0.53
    int samples = 1;
};

// A spherical area light: uniform radiance over its surface, emitted outward.
struct SphereLight {
    Vec3d position{0, 0, 0};
    double radius = 0.1;
    Vec3d color{1, 1, 1};
    double intensity = 1.0;  // radiance of its surface
    int samples = 1;
};

// A rectangular area light (a soft box): one-sided, emitting along +normal = edge_u x edge_v.
struct RectLight {
    Vec3d center{0, 0, 0};
    Vec3d edge_u{1, 0, 0}, edge_v{0, 1, 0};  // full edge vectors, world space
    Vec3d color{1, 1, 1};
    double intensity = 1.0;  // radiance of its surface
    int samples = 1;
};

// An environment light: a lat-long (equirectangular) HDR/EXR image around the scene, mapped as
// Blender maps an Environment Texture (with Blender's Z up as kao's +Y, its -Y front as kao's +Z;
// render/latlong.h): row 0 is straight up (+Y); left to right the columns wrap -X, -Z, +X (the
// image centre), +Z, back to -X. `rotation_deg` turns it about +Y, counter-clockwise seen from
// above: at 90 the image centre faces -Z.
struct EnvironmentLight {
    std::string image;                // path, resolved against the shot file's folder
    std::string color_space;          // its OCIO colour space (empty: the working space)
    double intensity = 1.0;           // multiplies the image's radiance
    double rotation_deg = 0.0;        // about world +Y, right-handed
    bool visible = false;             // the background shows it (else alpha 0 there)
    int samples = 1;
};

// A uniform sky: constant radiance from every direction (an environment without an image).
struct Sky {
    Vec3d color{0.6, 0.7, 0.9};
    double intensity = 0.3;  // radiance of the uniform sky, also the background's
    bool visible = false;    // background shows the sky (else transparent, alpha 0)
    int samples = 1;
};

struct ShotLights {
    std::vector<DistantLight> distant;
    std::vector<SphereLight> spheres;
    std::vector<RectLight> rects;
    std::optional<EnvironmentLight> environment;  // replaces the uniform sky when given
    Sky sky;
};

}  // namespace kao
