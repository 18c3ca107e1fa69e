// FrameRenderer: one frame's way through the code (docs/ARCHITECTURE.md): the shot evaluated at
// the frame, the patch network diced for that frame's camera, the Embree scene built, the image
// integrated. Each stage is timed for tools/bench. A plain function of its inputs: any frame can
// be rendered alone and comes out the same.
//
// Motion blur (RenderSettings::motion_blur): the shot is also evaluated at the shutter's time
// steps; the mesh diced at the frame's own time is re-evaluated on each step's patch network
// (the same patches and (u, w), so the same triangles) and the cameras of the steps make the
// rays. The motion AOV measures the same motion (MotionSpan); without blur, from the frame to
// the next. Whatever does not move (a shot without animated faces; a still camera) gets no time
// steps, so a still shot renders exactly as without blur. glTF props never get time steps.
#pragma once
#include "image/film.h"
#include "render/emitter.h"
#include "render/film_camera.h"
#include "render/integrator.h"
#include "render/ray_scene.h"
#include "scene/shot.h"
#include "tessellate/dicing_camera.h"
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace kao {

struct FrameTimings {
    double evaluate = 0, tessellate = 0, bvh = 0, trace = 0;
    double dicing_plan = 0;  // of `tessellate`: the segment counts (plan_dicing) before the mesh is made
};

// The dicing rate of a frame rendered with `settings` (DicingRate::for_frame; without its
// hidden-patch pass for the fast preview): the one rate of FrameRenderer and of whatever must
// trace the very same triangles (tools/bench --vs-cycles).
DicingRate frame_dicing_rate(const RenderSettings& settings);

// What a measuring caller (tools/bench) asks of a frame beyond its film; nothing of it changes
// the image.
struct FrameMeasuring {
    bool time_rays = false;   // RenderStats' seconds per ray kind
    bool keep_scene = false;  // FrameResult::scene and ::camera: the traced scene, for the ray ceiling
    RayPacking camera_packing = RayPacking::Packets8;
};

struct FrameResult {
    Film film;
    Mat4d world_to_camera, world_to_ndc;  // as OpenEXR's header attributes define them
    FrameTimings seconds;
    size_t triangles = 0;
    size_t time_steps = 1;  // of the traced mesh (1: no deformation blur)
    size_t camera_steps = 1;  // of the rays' camera (1: no camera blur)
    RenderStats stats;
    std::shared_ptr<const RayScene> scene;  // with FrameMeasuring::keep_scene: what was traced
    std::optional<FilmCamera> camera;       // and the frame's camera
    float frame_time = 0;                   // the pixel-centre rays' ray time
};

// The fast preview's scene of a still frame (render/preview_fast.h): `mesh`, diced from the
// state's network, with Pref per vertex on its reference patches, the state's eyeballs and the
// props. What FrameRenderer traces for every frame of a still preview shot, made the same way
// for the scene a caller hands it (StillGeometry).
std::shared_ptr<const RayScene> preview_scene(const RayDevice& device, const FrameState& state, TriangleMesh mesh,
                                              std::shared_ptr<const PropMesh> props);

// A still shot's geometry made by its caller: the world (build_world_surfaces) and the one scene
// every frame traces (preview_scene over a mesh of the world's network). For a caller that renders
// one still shot after another and keeps what it can of the tessellation between them (kao edit's
// view while a point is dragged: edit/view_renderer); `device` made the scene and outlives it.
struct StillGeometry {
    WorldSurfaces world;
    std::shared_ptr<const RayScene> scene;
};

// A frame evaluated, diced and its Embree scene built, not yet traced (frame_renderer.cpp).
struct PreparedFrame;
struct PreparedFrameDelete {
    void operator()(PreparedFrame* p) const;
};
using PreparedFramePtr = std::unique_ptr<PreparedFrame, PreparedFrameDelete>;

class FrameRenderer {
public:
    // `shaders`: one per shading slot; `emitters`: the shot's lights; both owned by the caller.
    FrameRenderer(const Shot& shot, std::vector<const SurfaceShader*> shaders, std::vector<const Emitter*> emitters);
    // A still shot (no animated face) whose frames all trace `geometry`'s scene: nothing is built
    // or diced here. RenderError for an animated shot.
    FrameRenderer(const Shot& shot, std::vector<const SurfaceShader*> shaders, std::vector<const Emitter*> emitters,
                  StillGeometry geometry);
    // `stop` (may be null): polled between stages and per tile; Stopped is thrown once it is set.
    FrameResult render(int frame, const StopRequest* stop = nullptr) const;
    // render() in its two halves: the shot evaluated, diced and built into an Embree scene; then
    // traced into the film. Each half is a plain function of its inputs too.
    PreparedFramePtr prepare(int frame, const StopRequest* stop = nullptr) const;
    FrameResult trace(PreparedFramePtr prepared, const StopRequest* stop = nullptr) const;
    // `frames` in order, each prepared while the one before it is traced (render/frame_prefetch):
    // `done` gets each frame's result, in order, before the next is traced. The same films as
    // render() frame by frame; a stage's seconds include the other frame's work that ran beside
    // it. What a stage throws comes out of render_run (Stopped included) once nothing runs any more.
    void render_run(const std::vector<int>& frames, const std::function<void(int, FrameResult&&)>& done,
                    const StopRequest* stop = nullptr) const;
    const Shot& shot() const { return shot_; }
    void set_measuring(const FrameMeasuring& m) { measuring_ = m; }

private:
    // The shot at a (fractional) frame time.
    FrameState state_at(double frame) const;
    // The fast preview's meshes for the whole shot (preview_meshes_).
    void dice_preview_meshes();
    // The frame's triangles: the preview's shot-wide mesh on the frame's network (with its Pref
    // per vertex when the frame's reference patches are the mesh's), or diced for the frame.
    struct FrameMesh {
        TriangleMesh mesh;
        std::shared_ptr<const MeshVertices> reference_vertices;  // null: Pref from the patches
    };
    FrameMesh frame_mesh(const FrameState& state, const FilmCamera& camera, FrameTimings& seconds) const;

    const Shot& shot_;
    std::vector<const SurfaceShader*> shaders_;
    std::vector<const Emitter*> emitters_;
    bool animated_;        // faces rebuilt every frame
    WorldSurfaces world_;  // the static shot's world, built once
    std::shared_ptr<const PropMesh> props_;  // the glTF props (static), gathered once; null: none
    RayDevice device_;
    // The fast preview's environment and sky, per emitter (render/preview_fast.h); empty otherwise.
    std::vector<std::optional<IrradianceSH>> preview_irradiance_;
    // The fast preview's meshes for an animated shot (render/preview_fast.h), one per topology its
    // surfaces take at up to kPreviewPlanFrames frames spread over its range (lips that touch at
    // rest share their borders; parted, they do not): each diced once on the first such frame's
    // network with, count by count, the finest of those frames' plans. A frame moves the vertices
    // of the mesh of its own topology onto its own network, or dices itself when none has it.
    // Empty for the full render and for a still shot.
    struct PreviewMesh {
        std::shared_ptr<const PatchNetwork> network;  // the network it was diced on
        TriangleMesh mesh;
        std::shared_ptr<const std::vector<BiquarticPatch>> reference;  // that frame's reference patches
        std::shared_ptr<const MeshVertices> reference_vertices;        // the mesh's vertices on them
    };
    std::vector<PreviewMesh> preview_meshes_;
    // A still shot's one scene, traced by every frame: the fast preview's (its surfaces, eyes and
    // props the same at every frame: one mesh with the finest of the frames' plans, built here),
    // or the caller's (StillGeometry). Null otherwise: every frame builds its own.
    std::shared_ptr<const RayScene> still_scene_;
    FrameMeasuring measuring_;
};

}  // namespace kao
