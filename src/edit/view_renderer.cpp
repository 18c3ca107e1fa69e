// ViewRenderer: the view's shot bound and its world gathered as the renderer would, its plan from
// the kept memo, the fast preview's scene of that mesh handed to FrameRenderer as the still shot's.
#include "edit/view_renderer.h"
#include "batch/shot_binding.h"
#include "inspection/inspection_views.h"
#include "render/frame_renderer.h"
#include "scene/prop_mesh.h"
#include "tessellate/dice.h"

namespace kao {

std::vector<PatchDicing> ViewRenderer::plan(const PatchNetwork& network, const DicingCamera& camera, const DicingRate& rate) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!memo_ || !memo_->plans_for(camera, rate)) memo_.emplace(camera, rate);
    return memo_->plan(network);
}

size_t ViewRenderer::patches_planned() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return memo_ ? memo_->patches_planned() : 0;
}

Image ViewRenderer::render(const Shot& shot, DecodedPhotos& photos) {
    const ShotBinding bound = bind_shot(shot, photos);
    WorldSurfaces world = build_world_surfaces(shot);
    const int frame = shot.frame_start;
    const FrameState state = evaluate(shot, world, frame);
    const FilmCamera camera(state.camera, shot.format);
    TriangleMesh mesh = dice(*state.network, plan(*state.network, camera.dicing_camera(), frame_dicing_rate(shot.settings)));
    auto props = shot.props.empty() ? nullptr : std::make_shared<const PropMesh>(combined_prop_mesh(shot));
    std::shared_ptr<const RayScene> scene = preview_scene(device_, state, std::move(mesh), std::move(props));
    const FrameRenderer renderer(shot, bound.shaders.per_surface(), bound.lights.emitters(),
                                 StillGeometry{std::move(world), std::move(scene)});
    return film_image(renderer.render(frame).film);
}

}  // namespace kao
