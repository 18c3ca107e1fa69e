// FrameRenderer: evaluate -> dice -> Embree -> integrate, timed; with motion, the shot at the
// shutter's time steps too.
#include "render/frame_renderer.h"
#include "render/frame_prefetch.h"
#include "base/error.h"
#include "base/stopwatch.h"
#include "render/motion_span.h"
#include "render/preview_fast.h"
#include "render/shutter.h"
#include "render/shutter_camera.h"
#include "tessellate/dice.h"
#include "tessellate/mesh_vertices.h"
#include <algorithm>
#include <cmath>

namespace kao {

namespace {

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
      preview_irradiance_(shot.settings.preview_fast ? preview_irradiance(emitters_) : decltype(preview_irradiance_){}) {
    if (shot.settings.preview_fast) dice_preview_meshes();
}

FrameRenderer::FrameRenderer(const Shot& shot, std::vector<const SurfaceShader*> shaders,
                             std::vector<const Emitter*> emitters, StillGeometry geometry)
    : shot_(shot), shaders_(std::move(shaders)), emitters_(std::move(emitters)), animated_(has_animation(shot)),
      world_(std::move(geometry.world)),
      preview_irradiance_(shot.settings.preview_fast ? preview_irradiance(emitters_) : decltype(preview_irradiance_){}),
      still_scene_(std::move(geometry.scene)) {
    if (animated_) throw RenderError(shot.path + ": a shot with an animated face has no still geometry");
    if (!still_scene_ || !world_.network) throw RenderError(shot.path + ": still geometry without a world or a scene");
}

std::shared_ptr<const RayScene> preview_scene(const RayDevice& device, const FrameState& state, TriangleMesh mesh,
                                              std::shared_ptr<const PropMesh> props) {
    std::shared_ptr<const MeshVertices> reference_vertices;
    if (state.reference) reference_vertices = std::make_shared<const MeshVertices>(vertices_on(mesh, *state.reference));
    auto scene = std::make_shared<RayScene>(device, std::move(mesh), *state.patch_surface, ray_spheres(state), SceneMotion{},
                                            std::move(props));
    scene->set_reference(state.reference);
    scene->set_reference_vertices(std::move(reference_vertices));
    return scene;
}

void FrameRenderer::dice_preview_meshes() {
    // The sampled frames grouped by topology (lips that touch at rest join their borders, and part
    // as the mouth opens), each group's plans merged count by count.
    struct Group {
        std::shared_ptr<const PatchNetwork> network;
        std::shared_ptr<const std::vector<BiquarticPatch>> reference;
        std::vector<PatchDicing> plan;
    };
    std::vector<Group> groups;
    const int first = shot_.frame_start, last = std::max(shot_.frame_start, shot_.frame_end);
    int previous = first - 1;
    for (int k = 0; k < kPreviewPlanFrames; ++k) {
        const int frame = first + int(std::lround(double(last - first) * k / (kPreviewPlanFrames - 1)));
        if (frame == previous) continue;
        previous = frame;
        const FrameState state = state_at(frame);
        const FilmCamera camera(state.camera, shot_.format);
        const std::vector<PatchDicing> own = plan_dicing(*state.network, camera.dicing_camera(), frame_dicing_rate(shot_.settings));
        const auto same = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
            return g.network == state.network || same_topology(*g.network, *state.network);
        });
        if (same == groups.end()) groups.push_back({state.network, state.reference, own});
        else take_finer(same->plan, own);
    }
    if (!animated_ && !groups.empty()) {
        // A still shot (its surfaces the same at every frame, only the camera moving): one scene.
        const FrameState state = state_at(shot_.frame_start);
        still_scene_ = preview_scene(device_, state, dice(*groups.front().network, groups.front().plan), props_);
        return;
    }
    for (const Group& g : groups) {
        PreviewMesh m{g.network, dice(*g.network, g.plan), g.reference, nullptr};
        if (g.reference) m.reference_vertices = std::make_shared<const MeshVertices>(vertices_on(m.mesh, *g.reference));
        preview_meshes_.push_back(std::move(m));
    }
}

namespace {

bool same_patches(const std::vector<BiquarticPatch>* a, const std::vector<BiquarticPatch>* b) {
    if (a == b) return true;
    if (!a || !b || a->size() != b->size()) return false;
    for (size_t p = 0; p < a->size(); ++p)
        if ((*a)[p].net() != (*b)[p].net()) return false;
    return true;
}

}  // namespace

FrameRenderer::FrameMesh FrameRenderer::frame_mesh(const FrameState& state, const FilmCamera& camera,
                                                   FrameTimings& seconds) const {
    const PatchNetwork& net = *state.network;
    for (const PreviewMesh& m : preview_meshes_) {
        if (m.network != state.network && !same_topology(*m.network, net)) continue;
        FrameMesh f{m.mesh, nullptr};
        if (m.network != state.network) {
            MeshVertices moved = vertices_on(f.mesh, net);
            f.mesh.positions = std::move(moved.positions);
            f.mesh.normals = std::move(moved.normals);
        }
        if (same_patches(m.reference.get(), state.reference.get())) f.reference_vertices = m.reference_vertices;
        return f;
    }
    const Stopwatch clock;
    const std::vector<PatchDicing> plan = plan_dicing(net, camera.dicing_camera(), frame_dicing_rate(shot_.settings));
    seconds.dicing_plan = clock.seconds();
    return {dice(net, plan), nullptr};
}

FrameState FrameRenderer::state_at(double frame) const {
    // An animated face is rebuilt for every time [S5.3]: part of evaluating the frame.
    return evaluate(shot_, animated_ ? build_world_surfaces(shot_, frame) : world_, frame);
}

// A frame evaluated, diced and built, waiting to be traced.
struct PreparedFrame {
    int frame = 0;
    FrameResult result;  // the matrices, triangles, time steps and the first three stages' seconds
    std::optional<FilmCamera> camera;
    Shutter shutter;
    MotionStates motion;
    bool blur = false;
    MotionGeometry moved;  // the motion AOV's two ends (without blur)
    std::shared_ptr<const RayScene> scene;
};

void PreparedFrameDelete::operator()(PreparedFrame* p) const { delete p; }

PreparedFramePtr FrameRenderer::prepare(int frame, const StopRequest* stop) const {
    PreparedFramePtr p(new PreparedFrame);
    p->frame = frame;
    FrameResult& r = p->result;
    Stopwatch clock;
    const FrameState state = state_at(frame);
    const FilmCamera& camera = p->camera.emplace(state.camera, shot_.format);
    r.world_to_camera = camera.exr_world_to_camera();
    r.world_to_ndc = camera.world_to_ndc();
    p->shutter = shutter_of(shot_.settings.motion_blur, frame);
    p->motion = evaluate_motion(motion_times(p->shutter, shot_.settings.aovs.motion, frame), frame, state, shot_.format,
                                animated_, [this](double t) { return state_at(t); });
    p->blur = p->shutter.blurs() && p->motion.any();
    r.seconds.evaluate = clock.seconds();
    throw_if_stopped(stop);

    if (still_scene_) {
        // A still shot's one scene, the preview's or the caller's: every frame traces it.
        p->scene = still_scene_;
        r.triangles = p->scene->mesh().triangle_count();
        return p;
    }
    clock.restart();
    FrameMesh diced = frame_mesh(state, camera, r.seconds);
    TriangleMesh& mesh = diced.mesh;
    r.triangles = mesh.triangle_count();
    // The same vertices on every time's network: Embree's steps when blurring, else the motion
    // AOV's two ends.
    p->moved = p->motion.deforms ? geometry_at(p->motion, mesh) : MotionGeometry{};
    SceneMotion steps;
    if (p->blur) {
        steps.vertices = std::move(p->moved.vertices);
        steps.spheres = std::move(p->moved.spheres);
        p->moved = {};
    }
    r.seconds.tessellate = clock.lap();

    auto scene =
        std::make_shared<RayScene>(device_, std::move(mesh), *state.patch_surface, ray_spheres(state), std::move(steps), props_);
    scene->set_reference(state.reference);
    scene->set_reference_vertices(std::move(diced.reference_vertices));
    r.time_steps = scene->mesh_steps();
    p->scene = std::move(scene);
    r.seconds.bvh = clock.seconds();
    throw_if_stopped(stop);
    return p;
}

FrameResult FrameRenderer::trace(PreparedFramePtr prepared, const StopRequest* stop) const {
    PreparedFrame& p = *prepared;
    FrameResult r = std::move(p.result);
    const RayScene& scene = *p.scene;
    const FilmCamera& camera = *p.camera;
    const MotionStates& motion = p.motion;
    const Stopwatch clock;
    const ShutterCamera cameras = p.blur && motion.camera_moves ? ShutterCamera(camera, motion.cameras) : ShutterCamera(camera);
    r.camera_steps = cameras.steps();
    const MotionSpan span = motion.any() ? span_of(motion, scene, p.moved, p.blur ? p.shutter.length() : 1.0) : MotionSpan{};
    IntegratorSettings is;
    is.samples = shot_.settings.samples;
    is.filter_width_px = shot_.settings.filter_width_px;
    // A seed other than 0 (tools/bench's independent references) moves every pixel's samples.
    is.frame_key = int64_t(p.frame) + int64_t(shot_.settings.sample_seed) * (int64_t(1) << 40);
    is.frame_time = p.blur ? p.shutter.ray_time(p.frame) : 0.0f;
    is.stop = stop;
    is.centre_samples = shot_.settings.preview_fast;
    is.max_light_samples = shot_.settings.preview_fast ? 1 : 0;
    for (const std::optional<IrradianceSH>& e : preview_irradiance_) is.emitter_irradiance.push_back(e ? &*e : nullptr);
    is.time_rays = measuring_.time_rays;
    is.camera_packing = measuring_.camera_packing;
    for (uint32_t slot = 0; slot < shaders_.size(); ++slot) is.slot_part.push_back(part_of_slot(shot_, slot));
    r.film = make_film(shot_.format, shot_.settings.overscan_percent, shot_.settings.aovs);
    render_image(scene, cameras, shaders_, emitters_, is, r.film, &r.stats, motion.any() ? &span : nullptr);
    r.seconds.trace = clock.seconds();
    if (measuring_.keep_scene) {
        r.scene = p.scene;
        r.camera = camera;
        r.frame_time = is.frame_time;
    }
    return r;
}

FrameResult FrameRenderer::render(int frame, const StopRequest* stop) const { return trace(prepare(frame, stop), stop); }

void FrameRenderer::render_run(const std::vector<int>& frames, const std::function<void(int, FrameResult&&)>& done,
                               const StopRequest* stop) const {
    FramePrefetch ahead(*this, stop);
    for (size_t i = 0; i < frames.size(); ++i) {
        PreparedFramePtr prepared =
            ahead.take(frames[i], i + 1 < frames.size() ? std::optional<int>(frames[i + 1]) : std::nullopt);
        done(frames[i], trace(std::move(prepared), stop));
    }
}

}  // namespace kao
