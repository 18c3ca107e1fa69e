// FrameRenderer: evaluate -> dice -> Embree -> integrate, timed.
#include "render/frame_renderer.h"
#include "tessellate/dice.h"
#include <chrono>

namespace kao {

namespace {
double since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

FrameRenderer::FrameRenderer(const Shot& shot, std::vector<const SurfaceShader*> shaders,
                             std::vector<const Emitter*> emitters)
    : shot_(shot), shaders_(std::move(shaders)), emitters_(std::move(emitters)), animated_(has_animation(shot)),
      world_(animated_ ? WorldSurfaces{} : build_world_surfaces(shot)) {}

FrameResult FrameRenderer::render(int frame) const {
    FrameResult r;
    auto t0 = std::chrono::steady_clock::now();
    // An animated face is rebuilt for every frame [S5.3]: part of evaluating the frame.
    const FrameState state = evaluate(shot_, animated_ ? build_world_surfaces(shot_, frame) : world_, frame);
    const FilmCamera camera(state.camera, shot_.format);
    r.world_to_camera = camera.exr_world_to_camera();
    r.world_to_ndc = camera.world_to_ndc();
    r.seconds.evaluate = since(t0);

    t0 = std::chrono::steady_clock::now();
    DicingRate rate;
    rate.pixels = shot_.settings.dicing_rate_px;
    rate.offscreen_scale = shot_.settings.offscreen_dicing_scale;
    TriangleMesh mesh = dice(*state.network, camera.dicing_camera(), rate);
    r.triangles = mesh.triangle_count();
    r.seconds.tessellate = since(t0);

    t0 = std::chrono::steady_clock::now();
    std::vector<RaySphere> spheres;
    for (const WorldSphere& s : state.spheres)
        spheres.push_back({to_float(s.center), float(s.radius), to_float(s.forward), s.slot});
    RayScene scene(device_, std::move(mesh), *state.patch_surface, std::move(spheres));
    scene.set_reference(state.reference);
    r.seconds.bvh = since(t0);

    t0 = std::chrono::steady_clock::now();
    IntegratorSettings is;
    is.samples = shot_.settings.samples;
    is.filter_width_px = shot_.settings.filter_width_px;
    is.frame_key = frame;
    for (uint32_t slot = 0; slot < shaders_.size(); ++slot) is.slot_part.push_back(part_of_slot(shot_, slot));
    r.film = make_film(shot_.format, shot_.settings.overscan_percent, shot_.settings.aovs);
    render_image(scene, camera, shaders_, emitters_, is, r.film, &r.stats);
    r.seconds.trace = since(t0);
    return r;
}

}  // namespace kao
