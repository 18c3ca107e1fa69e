// The coarse depth buffer that a frame's dicing uses to find hidden patches (tessellate/
// patch_visibility.h) on the demo face: a camera ray through any pixel centre of frame 50 never
// lands on a patch it calls hidden (those are diced four times coarser), and it does call the far
// side of the head, the back of the mouth and the like hidden: a good part of the network.
#include "io/shot_file.h"
#include "support/demo_face_shot.h"
#include "render/film_camera.h"
#include "render/ray_scene.h"
#include "tessellate/dice.h"
#include "tessellate/patch_visibility.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

TEST(HiddenPatchesFace, TheCameraNeverSeesAPatchTheDepthBufferHides) {
    DecodedPhotos photos;
    Shot shot = test::demo_face_shot(960, 540, photos);
    const FrameState state = evaluate(shot, build_world_surfaces(shot, 50), 50);
    const FilmCamera camera(state.camera, shot.format);
    const std::vector<uint8_t> hidden = hidden_patches(*state.network, camera.dicing_camera());
    size_t hidden_count = 0;
    for (uint8_t h : hidden) hidden_count += h;
    EXPECT_GT(hidden_count, state.network->size() / 5);  // 1406 of 5166 when this was written
    EXPECT_LT(hidden_count, state.network->size());

    // The length rule's fine mesh, with the eyeballs as the frame has them (the buffer leaves them
    // out, so what they cover counts as seen).
    DicingRate rate;
    rate.pixels = 2.0;
    const TriangleMesh mesh = dice(*state.network, camera.dicing_camera(), rate);
    std::vector<RaySphere> eyeballs;
    for (const WorldSphere& s : state.spheres) eyeballs.push_back({to_float(s.center), float(s.radius), to_float(s.forward), s.slot});
    RayDevice device;
    const RayScene scene(device, mesh, *state.patch_surface, eyeballs);
    int hits = 0, on_hidden = 0;
    for (int y = 0; y < shot.format.height; ++y)
        for (int x = 0; x < shot.format.width; ++x) {
            Vec3f origin, direction;
            camera.generate_ray(x + 0.5, y + 0.5, origin, direction);
            const RayHit hit = scene.intersect(Ray{origin, direction});
            if (!hit.found() || hit.geometry != RayScene::kMeshGeometry) continue;
            ++hits;
            if (hidden[mesh.triangle_patch[hit.element]]) {
                ++on_hidden;
                if (on_hidden <= 10) ADD_FAILURE() << "pixel " << x << ", " << y << ": patch " << mesh.triangle_patch[hit.element];
            }
        }
    EXPECT_GT(hits, 30000);
    EXPECT_EQ(on_hidden, 0);
}

}  // namespace
}  // namespace kao
