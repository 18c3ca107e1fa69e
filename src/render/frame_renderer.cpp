// FrameRenderer: evaluate -> dice -> Embree -> integrate, timed; with motion, the shot at the
// shutter's time steps too.
#include "render/frame_renderer.h"
#include "base/error.h"
#include "render/motion_span.h"
#include "render/preview_fast.h"
#include "render/shutter.h"
#include "render/shutter_camera.h"
#include "tessellate/dice.h"
#include "tessellate/mesh_vertices.h"
#include <chrono>

namespace kao {

namespace {

double since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<RaySphere> ray_spheres(const FrameState& state) {
    std::vector<RaySphere> spheres;
    for (const WorldSphere& s : state.spheres)
        spheres.push_back({to_float(s.center), float(s.radius), to_float(s.forward), s.slot});
    return spheres;
}

bool same_camera(const CameraState& a, const CameraState& b) {
    return a.camera_to_world == b.camera_to_world && a.focal_mm == b.focal_mm && a.filmback_w_mm == b.filmback_w_mm;
}

// The shot at the times that motion needs: the shutter's steps when the frame blurs, else (for
// the motion AOV alone) the frame and the next one.
struct MotionStates {
    std::vector<FrameState> states;  // one per time
    std::vector<FilmCamera> cameras;
    bool deforms = false;       // the surfaces change between the times (animated faces)
    bool camera_moves = false;  // the camera does
    bool any() const { return deforms || camera_moves; }
};

// The times that motion needs (see MotionStates); none without blur or a motion AOV.
std::vector<double> motion_times(const Shutter& shutter, bool motion_aov, int frame) {
    std::vector<double> times;
    if (shutter.blurs())
        for (int k = 0; k < shutter.steps; ++k) times.push_back(shutter.step_time(k));
    else if (motion_aov)
        times = {double(frame), frame + 1.0};
    return times;
}

// The shot at `times` (state_at: time -> FrameState; `frame_state` is reused at the frame's own).
template <class StateAt>
MotionStates evaluate_motion(const std::vector<double>& times, int frame, const FrameState& frame_state,
                             const Format& format, bool animated, const StateAt& state_at) {
    MotionStates m;
    for (double t : times) {
        m.states.push_back(t == double(frame) ? frame_state : state_at(t));
        const FrameState& s = m.states.back();
        m.cameras.emplace_back(s.camera, format);
        m.camera_moves = m.camera_moves || !same_camera(s.camera, frame_state.camera);
        // The frame's mesh is re-evaluated at every time: its shared vertices must stay shared.
        if (animated && !same_topology(*s.network, *frame_state.network))
            throw RenderError("frame " + std::to_string(frame) + ": the surface's topology at frame time " +
                              std::to_string(t) +
                              " differs from the frame's (patch borders join or part within the motion span)");
    }
    m.deforms = animated && !m.states.empty();
    return m;
}

// The mesh's vertices and the spheres at each of the motion's times.
struct MotionGeometry {
    std::vector<MeshVertices> vertices;
    std::vector<std::vector<RaySphere>> spheres;
};
MotionGeometry geometry_at(const MotionStates& motion, const TriangleMesh& mesh) {
    MotionGeometry g;
    for (const FrameState& s : motion.states) {
        g.vertices.push_back(vertices_on(mesh, *s.network));
        g.spheres.push_back(ray_spheres(s));
    }
    return g;
}

// What the motion AOV measures: the first and last of the motion's times, the geometry from
// `ends` (the AOV's own, without blur) or else from the scene's steps (still: the scene's own).
MotionSpan span_of(const MotionStates& motion, const RayScene& scene, const MotionGeometry& ends, double frames) {
    MotionSpan span = MotionSpan::over_steps(scene, motion.cameras.front(), motion.cameras.back(), frames);
    if (!ends.vertices.empty()) {
        span.vertices[0] = &ends.vertices.front().positions;
        span.vertices[1] = &ends.vertices.back().positions;
        span.spheres[0] = &ends.spheres.front();
        span.spheres[1] = &ends.spheres.back();
    }
    return span;
}

}  // namespace

DicingRate frame_dicing_rate(const RenderSettings& settings) {
    DicingRate r = DicingRate::for_frame(settings.dicing_rate_px, settings.offscreen_dicing_scale);
    if (settings.preview_fast) r.coarser_hidden = false;  // no hidden-patch pass (render/preview_fast.h)
    return r;
}

FrameRenderer::FrameRenderer(const Shot& shot, std::vector<const SurfaceShader*> shaders,
                             std::vector<const Emitter*> emitters)
    : shot_(shot), shaders_(std::move(shaders)), emitters_(std::move(emitters)), animated_(has_animation(shot)),
      world_(animated_ ? WorldSurfaces{} : build_world_surfaces(shot)),
      props_(shot.props.empty() ? nullptr : std::make_shared<const PropMesh>(combined_prop_mesh(shot))),
      preview_irradiance_(shot.settings.preview_fast ? preview_irradiance(emitters_) : decltype(preview_irradiance_){}) {}

FrameState FrameRenderer::state_at(double frame) const {
    // An animated face is rebuilt for every time [S5.3]: part of evaluating the frame.
    return evaluate(shot_, animated_ ? build_world_surfaces(shot_, frame) : world_, frame);
}

FrameResult FrameRenderer::render(int frame, const StopRequest* stop) const {
    FrameResult r;
    auto t0 = std::chrono::steady_clock::now();
    const FrameState state = state_at(frame);
    const FilmCamera camera(state.camera, shot_.format);
    r.world_to_camera = camera.exr_world_to_camera();
    r.world_to_ndc = camera.world_to_ndc();
    const Shutter shutter = shutter_of(shot_.settings.motion_blur, frame);
    const MotionStates motion =
        evaluate_motion(motion_times(shutter, shot_.settings.aovs.motion, frame), frame, state, shot_.format, animated_,
                        [this](double t) { return state_at(t); });
    const bool blur = shutter.blurs() && motion.any();
    r.seconds.evaluate = since(t0);
    throw_if_stopped(stop);

    t0 = std::chrono::steady_clock::now();
    const std::vector<PatchDicing> plan = plan_dicing(*state.network, camera.dicing_camera(), frame_dicing_rate(shot_.settings));
    r.seconds.dicing_plan = since(t0);
    TriangleMesh mesh = dice(*state.network, plan);
    r.triangles = mesh.triangle_count();
    // The same vertices on every time's network: Embree's steps when blurring, else the motion
    // AOV's two ends.
    MotionGeometry moved = motion.deforms ? geometry_at(motion, mesh) : MotionGeometry{};
    SceneMotion steps;
    if (blur) {
        steps.vertices = std::move(moved.vertices);
        steps.spheres = std::move(moved.spheres);
        moved = {};
    }
    r.seconds.tessellate = since(t0);

    t0 = std::chrono::steady_clock::now();
    const auto traced =
        std::make_shared<RayScene>(device_, std::move(mesh), *state.patch_surface, ray_spheres(state), std::move(steps), props_);
    RayScene& scene = *traced;
    scene.set_reference(state.reference);
    r.time_steps = scene.mesh_steps();
    r.seconds.bvh = since(t0);
    throw_if_stopped(stop);

    t0 = std::chrono::steady_clock::now();
    const ShutterCamera cameras = blur && motion.camera_moves ? ShutterCamera(camera, motion.cameras) : ShutterCamera(camera);
    r.camera_steps = cameras.steps();
    const MotionSpan span = motion.any() ? span_of(motion, scene, moved, blur ? shutter.length() : 1.0) : MotionSpan{};
    IntegratorSettings is;
    is.samples = shot_.settings.samples;
    is.filter_width_px = shot_.settings.filter_width_px;
    // A seed other than 0 (tools/bench's independent references) moves every pixel's samples.
    is.frame_key = int64_t(frame) + int64_t(shot_.settings.sample_seed) * (int64_t(1) << 40);
    is.frame_time = blur ? shutter.ray_time(frame) : 0.0f;
    is.stop = stop;
    is.centre_samples = shot_.settings.preview_fast;
    is.max_light_samples = shot_.settings.preview_fast ? 1 : 0;
    for (const std::optional<IrradianceSH>& e : preview_irradiance_) is.emitter_irradiance.push_back(e ? &*e : nullptr);
    is.time_rays = measuring_.time_rays;
    is.camera_packing = measuring_.camera_packing;
    for (uint32_t slot = 0; slot < shaders_.size(); ++slot) is.slot_part.push_back(part_of_slot(shot_, slot));
    r.film = make_film(shot_.format, shot_.settings.overscan_percent, shot_.settings.aovs);
    render_image(scene, cameras, shaders_, emitters_, is, r.film, &r.stats, motion.any() ? &span : nullptr);
    r.seconds.trace = since(t0);
    if (measuring_.keep_scene) {
        r.scene = traced;
        r.camera = camera;
        r.frame_time = is.frame_time;
    }
    return r;
}

}  // namespace kao
