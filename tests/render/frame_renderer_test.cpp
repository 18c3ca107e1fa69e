// FrameRenderer's sampling seed (RenderSettings::sample_seed): 0, what every shot file renders
// with, leaves the frame as the frame number alone seeds it; another seed moves the pixels'
// samples (an independent image of the same frame: tools/bench --vs-cycles' references), with the
// same picture on average. A run of frames (render_run) gives the films render gives one by one,
// and stops when asked; a fast-preview frame depends on the shot alone.
#include "batch/shot_binding.h"
#include "io/shot_file.h"
#include "render/preview_fast.h"
#include "support/shot_json.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

std::vector<float> rgb_of(const Shot& shot) {
    DecodedPhotos photos;
    const Film film = bind_shot(shot, photos).renderer()->render(1).film;
    std::vector<float> rgb;
    for (size_t i = 0; i < film.rgba.size(); i += 4) rgb.insert(rgb.end(), &film.rgba[i], &film.rgba[i] + 3);
    return rgb;
}

TEST(FrameRenderer, ASampleSeedMovesTheSamplesNotThePicture) {
    nlohmann::json j = test::minimal_shot();
    j["format"] = {{"width", 48}, {"height", 27}};
    j["render"] = {{"samples", 4}};
    j["lights"] = nlohmann::json::array(
        {{{"type", "sphere"}, {"position", {1, 1, 2}}, {"radius", 0.5}, {"intensity", 4}}});
    Shot shot = load_shot(test::write_shot("sample_seed", j));
    const std::vector<float> seed0 = rgb_of(shot);
    shot.settings.sample_seed = 0;
    EXPECT_EQ(rgb_of(shot), seed0);
    shot.settings.sample_seed = 1;
    const std::vector<float> seed1 = rgb_of(shot);
    size_t differ = 0;
    double sum0 = 0, sum1 = 0;
    for (size_t i = 0; i < seed0.size(); ++i) {
        differ += seed0[i] != seed1[i];
        sum0 += seed0[i];
        sum1 += seed1[i];
    }
    EXPECT_GT(differ, seed0.size() / 10);  // the soft light's noise differs in most lit pixels
    ASSERT_GT(sum0, 0);
    EXPECT_NEAR(sum1 / sum0, 1.0, 0.02);
}


// The demo face (animated: every frame rebuilds it; its lips join and part over the shot) at a
// small size.
Shot small_demo_face(DecodedPhotos& photos, bool preview) {
    Shot shot = load_shot(std::string(KAO_SOURCE_DIR) + "/scenes/demo/face.json", photos);
    shot.format.width = 96;
    shot.format.height = 54;
    shot.settings.samples = 2;
    if (preview) make_preview_fast(shot.settings);
    return shot;
}

bool same_film(const Film& a, const Film& b) { return a.rgba == b.rgba && a.depth == b.depth; }

TEST(FrameRenderer, ARunGivesTheFramesRenderGivesOneByOne) {
    // render_run prepares each frame while the one before it is traced: the same films, in order.
    for (const bool preview : {true, false}) {
        DecodedPhotos photos;
        const Shot shot = small_demo_face(photos, preview);
        const ShotBinding bound = bind_shot(shot, photos);
        const auto renderer = bound.renderer();
        const std::vector<int> frames = {44, 12, 13};
        std::vector<int> order;
        std::vector<Film> films;
        renderer->render_run(frames, [&](int f, FrameResult&& r) {
            order.push_back(f);
            films.push_back(std::move(r.film));
        });
        EXPECT_EQ(order, frames);
        ASSERT_EQ(films.size(), frames.size());
        for (size_t k = 0; k < frames.size(); ++k)
            EXPECT_TRUE(same_film(films[k], renderer->render(frames[k]).film)) << "frame " << frames[k] << " preview " << preview;
    }
}

TEST(FrameRenderer, ARunStopsWhereItIsAskedToAndSaysSo) {
    DecodedPhotos photos;
    const Shot shot = small_demo_face(photos, true);
    const ShotBinding bound = bind_shot(shot, photos);
    const auto renderer = bound.renderer();
    StopRequest stop;
    int done = 0;
    EXPECT_THROW(renderer->render_run({10, 11, 12, 13}, [&](int, FrameResult&&) {
        if (++done == 2) stop.request(15);
    }, &stop), Stopped);
    EXPECT_EQ(done, 2);
}

TEST(FrameRenderer, APreviewFrameDependsOnTheShotAloneNotOnTheFramesBeforeIt) {
    // The preview's shot-wide meshes are made with the renderer, from the shot: a frame rendered
    // first by a fresh renderer is the one a renderer that has rendered others gives.
    DecodedPhotos photos;
    const Shot shot = small_demo_face(photos, true);
    const ShotBinding bound = bind_shot(shot, photos);
    const auto warm = bound.renderer();
    warm->render(80);
    warm->render(3);
    const FrameResult after = warm->render(45);
    const FrameResult fresh = bound.renderer()->render(45);
    EXPECT_TRUE(same_film(after.film, fresh.film));
    EXPECT_EQ(after.triangles, fresh.triangles);
    // Its frames share the triangles of their topology: no frame of the shot plans its own.
    EXPECT_EQ(after.seconds.dicing_plan, 0.0);
}

TEST(FrameRenderer, AStillShotsPreviewTracesOneSceneWhateverTheCamera) {
    nlohmann::json j = test::minimal_shot();
    j["format"] = {{"width", 48}, {"height", 27}};
    j["lights"] = nlohmann::json::array({{{"type", "distant"}, {"direction", {0.3, 0.5, 1}}, {"intensity", 2}}});
    j["camera"]["keys"] = {{{"frame", 1}, {"position", {0, 0, 5}}, {"look_at", {0, 0, 0}}},
                           {{"frame", 10}, {"position", {3, 1, 4}}, {"look_at", {0, 0, 0}}}};
    Shot shot = load_shot(test::write_shot("still_preview", j));
    make_preview_fast(shot.settings);
    DecodedPhotos photos;
    const ShotBinding bound = bind_shot(shot, photos);
    const auto renderer = bound.renderer();
    FrameMeasuring keep;
    keep.keep_scene = true;
    renderer->set_measuring(keep);
    const FrameResult a = renderer->render(2), b = renderer->render(9);
    EXPECT_EQ(a.scene, b.scene) << "one scene for the shot";
    EXPECT_EQ(a.seconds.bvh, 0.0);
    EXPECT_NE(a.film.rgba, b.film.rgba) << "seen from where each frame's camera is";
    const auto fresh = bound.renderer();
    EXPECT_EQ(fresh->render(9).film.rgba, b.film.rgba);
}

}  // namespace
}  // namespace kao
