// Shot: the in-memory scene of one shot file: output format, frame rate and range, surfaces
// placed in the world, the camera path, lights and render settings. io/ fills it from JSON.
#pragma once
#include "scene/camera_path.h"
#include "scene/face_animation.h"
#include "face/face_description.h"
#include "face/face_surface.h"
#include "face/photo_reconstruction.h"
#include "scene/frame_rate.h"
#include "scene/timecode.h"
#include <optional>
#include "surface/patch_network.h"
#include <memory>
#include <string>
#include <vector>

namespace kao {

struct Format {
    int width = 640;
    int height = 360;
    double pixel_aspect = 1.0;  // pixel width / pixel height
};

struct SurfaceMaterial {
    Vec3d albedo{0.6, 0.6, 0.6};
};

// A surface as the shot file gives it: control nets in its own frame, and where it stands.
struct Surface {
    std::string name;
    std::vector<BiquarticPatch> patches;
    Mat4d transform;  // object to world
    SurfaceMaterial material;
};

// A face placed in the shot: its face file's photos and points, reconstructed [S4.3]; the surface
// is built from them for every frame [S3].
struct FaceInstance {
    std::string id;
    FaceDescription description;
    PhotoReconstruction reconstruction;
    Mat4d transform;  // face to world
    // A surface already built (a posed face, or one built with options the shot cannot
    // express): rendered as it is instead of being built from the description.
    std::shared_ptr<const FaceSurface> built;
    // Expressions, speech and gaze over the shot [S5.3]; with them, `neutral` is the neutral
    // build every frame's rebuild starts from.
    std::shared_ptr<const FaceAnimation> animation;
    std::shared_ptr<const FaceSurface> neutral;
    // The neutral build's patches as photographed: every frame's texture reference (Pref), so
    // the photos stay on the skin however the expressions move it.
    std::shared_ptr<const std::vector<BiquarticPatch>> neutral_reference;
};

// The neutral build input of a face: its reconstructed points and its face file's parameters.
FaceBuildInput neutral_input(const FaceInstance& face);
// The face's surface at a frame: as built, as animated, or neutral.
FaceSurface face_at(const FaceInstance& face, const CameraPath& camera, double frame);

struct DistantLight {
    Vec3d direction{0.3, 1.0, 0.5};  // toward the light, world space
    Vec3d color{1, 1, 1};
    double intensity = 3.0;          // irradiance on a surface facing the light
};

struct Sky {
    Vec3d color{0.6, 0.7, 0.9};
    double intensity = 0.3;  // radiance of the uniform sky, also the background's
    bool visible = false;    // background shows the sky (else transparent, alpha 0)
};

struct RenderSettings {
    int samples = 16;             // samples per pixel
    double dicing_rate_px = 1.0;  // target tessellation edge length in pixels
    double offscreen_dicing_scale = 4.0;
    std::string compression = "zip";
    double filter_width_px = 2.0;  // pixel filter support (tent/Blackman-Harris width)
};

// The shot's colour management: an OCIO config and working space (empty: kao's default config
// and its scene_linear role).
struct ColorSettings {
    std::string config;
    std::string working_space;
};

struct Shot {
    std::string path;  // the file it came from, for messages
    ColorSettings color;
    Format format;
    FrameRate rate;
    int frame_start = 1, frame_end = 1;
    std::optional<Timecode> timecode;  // the SMPTE timecode of frame_start, if the shot gives one
    std::vector<Surface> surfaces;
    std::vector<FaceInstance> faces;  // shading slots after the surfaces: see face_slot
    CameraPath camera;
    DistantLight light;
    Sky sky;
    RenderSettings settings;
    std::string output;  // frame pattern, relative paths already resolved against the shot file
};

// Shading slots: the shot's surfaces first, then each face's parts (skin, cavity, teeth), then
// the eyeballs (two per face).
uint32_t face_slot(const Shot& shot, size_t face, FacePart part);
uint32_t eye_slot(const Shot& shot, size_t face, int eye);

// An eyeball in the world: a sphere with its gaze axis and shading slot.
struct WorldSphere {
    Vec3d center;
    double radius = 0;
    Vec3d forward;
    uint32_t slot = 0;
};

// What the renderer needs for one frame: the world-space patch network (with the shading slot of
// each patch: a surface, or after them a face) and the camera at that time.
struct FrameState {
    double frame = 0;
    std::shared_ptr<const PatchNetwork> network;
    std::shared_ptr<const std::vector<uint32_t>> patch_surface;
    std::shared_ptr<const std::vector<BiquarticPatch>> reference;  // per patch, as photographed
    std::vector<WorldSphere> spheres;
    CameraState camera;
};

// The world-space network of all the shot's surfaces, for frames that share it.
struct WorldSurfaces {
    std::shared_ptr<const PatchNetwork> network;
    std::shared_ptr<const std::vector<uint32_t>> patch_surface;
    // Each patch as the photos show it (Pref): faces' textures are projected from it.
    std::shared_ptr<const std::vector<BiquarticPatch>> reference;
    std::vector<WorldSphere> spheres;
};
WorldSurfaces build_world_surfaces(const Shot& shot, double frame = 0);
// Whether the shot's surfaces change from frame to frame (an animated face): then the world is
// built for every frame.
bool has_animation(const Shot& shot);

// The timecode of a frame (none if the shot gives no start).
std::optional<Timecode> timecode_of(const Shot& shot, int frame);

// The state of the shot at one frame (fractional for motion-blur sample times).
FrameState evaluate(const Shot& shot, const WorldSurfaces& world, double frame);

}  // namespace kao
