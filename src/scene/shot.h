// Shot: the in-memory scene of one shot file: output format, frame rate and range, surfaces
// placed in the world, the camera path, lights and render settings. io/ fills it from JSON.
#pragma once
#include "scene/camera_path.h"
#include "scene/exr_compression.h"
#include "scene/face_animation.h"
#include "scene/face_instance.h"
#include "scene/lights.h"
#include "face/face_description.h"
#include "face/face_surface.h"
#include "face/photo_choice.h"
#include "face/photo_reconstruction.h"
#include "scene/frame_rate.h"
#include "scene/prop_mesh.h"
#include "scene/prop_texture.h"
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

// A prop's basic material: diffuse albedo plus a rough dielectric specular lobe (specular 0: pure
// Lambert). A shadow catcher is invisible in RGB and gives only the shadow it receives (the
// `shadow` AOV and alpha), so a face's shadow lands on the live plate.
struct SurfaceMaterial {
    Vec3d albedo{0.6, 0.6, 0.6};
    double specular = 0.0;   // Fresnel reflectance at normal incidence (0.04 for most dielectrics)
    double roughness = 0.5;  // GGX alpha = roughness^2
    bool shadow_catcher = false;
};

// A surface as the shot file gives it: control nets in its own frame, and where it stands.
struct Surface {
    std::string name;
    std::vector<BiquarticPatch> patches;
    Mat4d transform;  // object to world
    SurfaceMaterial material;
};

// A prop's material (from its glTF, with the shot's overrides): the prop material, whose albedo
// multiplies the base-colour texture when there is one.
struct PropMaterial {
    std::string name;
    SurfaceMaterial surface;
    std::shared_ptr<const PropTexture> base_color;  // null: the albedo alone
};

// A prop or reference mesh from a glTF file, placed in the world (static: props never move).
struct Prop {
    std::string file;  // the glTF, for messages
    PropMesh mesh;     // triangle_material indexes `materials`
    std::vector<PropMaterial> materials;
};

// The AOVs written beside R, G, B, A (docs/ARCHITECTURE.md has the channel names): Z is on by
// default, the rest when the shot asks for them.
struct AovSelection {
    bool z = true;
    bool normal = false;    // N.X/Y/Z: world shading normal at the pixel centre
    bool position = false;  // P.X/Y/Z: world position at the pixel centre
    bool motion = false;    // motion.X/Y: screen-space pixels per frame
    bool albedo = false;    // albedo.R/G/B: filtered, premultiplied like the beauty
    bool part = false;      // partId: the FramePart at the pixel centre
    bool shadow = false;    // shadow: the shadow catchers' matte, filtered
};

// Motion blur: the shutter as a fraction of a frame (0.5 = 180 degrees), centred on the frame or
// opening on it; `steps` Embree time steps of deformation and camera motion over the shutter.
struct MotionBlur {
    double shutter = 0.0;  // 0: no blur
    bool centered = true;  // else the shutter opens at the frame
    int steps = 2;
};


struct RenderSettings {
    int samples = 16;             // samples per pixel
    double dicing_rate_px = 1.0;  // target tessellation edge length in pixels
    double offscreen_dicing_scale = 4.0;
    ExrCompression compression = ExrCompression::Zip;
    double filter_width_px = 2.0;  // the tent pixel filter's support, pixels (twice its radius)
    AovSelection aovs;
    double overscan_percent = 0.0;  // data window larger than the display window, per side
    MotionBlur motion_blur;
    // The fast preview (`kao render --preview-fast`, render/preview_fast.h): one sample through
    // each pixel's centre, one sample per light, coarser dicing without the hidden-patch pass.
    bool preview_fast = false;
    // Shifts the sampler's sequence (0, every shot file's: the frame number alone seeds it). tools/bench
    // renders its equal-error references with another seed, so they share no samples with the counts.
    uint32_t sample_seed = 0;
};

// The shot's colour management: an OCIO config and working space (empty: kao's default config
// and its scene_linear role).
struct ColorSettings {
    std::string config;
    std::string working_space;
};

struct Shot {
    std::string path;  // the file it came from, for messages
    std::string hash;  // of the bytes read from it (io/file_hash; empty for a shot made in memory)
    ColorSettings color;
    Format format;
    FrameRate rate;
    int frame_start = 1, frame_end = 1;
    std::optional<Timecode> timecode;  // the SMPTE timecode of frame_start, if the shot gives one
    std::vector<Surface> surfaces;
    std::vector<FaceInstance> faces;  // shading slots after the surfaces: see face_slot
    std::vector<Prop> props;          // glTF props: shading slots after the eyeballs (prop_slot)
    CameraPath camera;
    ShotLights lights;
    RenderSettings settings;
    std::string output;  // frame pattern, relative paths already resolved against the shot file
};

// Shading slots: the shot's surfaces first, then each face's parts (skin, cavity, teeth), then
// the eyeballs (two per face), then each glTF prop's materials.
uint32_t face_slot(const Shot& shot, size_t face, FacePart part);
uint32_t eye_slot(const Shot& shot, size_t face, int eye);
uint32_t prop_slot(const Shot& shot, size_t prop, size_t material);

// What a shading slot is, as the partId AOV numbers it (0 where nothing was hit).
enum class FramePart : uint8_t { None = 0, Skin = 1, Eye = 2, Teeth = 3, Cavity = 4, Prop = 5 };
FramePart part_of_slot(const Shot& shot, uint32_t slot);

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
