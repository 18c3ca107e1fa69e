// FramePrefetch: the frame asked for is the frame given, whether it was prepared ahead or not
// (a batch skips complete frames under --resume), and a stop during a preparation comes out for
// the frame it was preparing.
#include "render/frame_prefetch.h"
#include "batch/shot_binding.h"
#include "io/shot_file.h"
#include "support/shot_json.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

Shot small_shot() {
    nlohmann::json j = test::minimal_shot();
    j["format"] = {{"width", 32}, {"height", 18}};
    j["render"] = {{"samples", 1}};
    j["frames"] = {1, 20};
    j["lights"] = nlohmann::json::array({{{"type", "distant"}, {"direction", {0.3, 0.5, 1}}, {"intensity", 2}}});
    j["camera"]["keys"] = {{{"frame", 1}, {"position", {0, 0, 20}}, {"look_at", {0, 0, 0}}},
                           {{"frame", 20}, {"position", {8, 2, 16}}, {"look_at", {0, 0, 0}}}};
    return load_shot(test::write_shot("frame_prefetch", j));
}

TEST(FramePrefetch, GivesTheFrameAskedForPreparedAheadOrNot) {
    DecodedPhotos photos;
    const Shot shot = small_shot();
    const ShotBinding bound = bind_shot(shot, photos);
    const auto renderer = bound.renderer();
    FramePrefetch ahead(*renderer, nullptr);
    const auto film_of = [&](PreparedFramePtr p) { return renderer->trace(std::move(p)).film.rgba; };
    EXPECT_EQ(film_of(ahead.take(3, 4)), renderer->render(3).film.rgba);   // prepared now, 4 ahead
    EXPECT_EQ(film_of(ahead.take(4, 5)), renderer->render(4).film.rgba);   // prepared ahead
    EXPECT_EQ(film_of(ahead.take(17, 18)), renderer->render(17).film.rgba);  // 5 was prepared for nothing
    EXPECT_EQ(film_of(ahead.take(18, std::nullopt)), renderer->render(18).film.rgba);
    EXPECT_NE(renderer->render(3).film.rgba, renderer->render(17).film.rgba) << "the camera moves";
}

TEST(FramePrefetch, AStopComesOutForTheFrameBeingPrepared) {
    DecodedPhotos photos;
    const Shot shot = small_shot();
    const ShotBinding bound = bind_shot(shot, photos);
    const auto renderer = bound.renderer();
    StopRequest stop;
    FramePrefetch ahead(*renderer, &stop);
    EXPECT_NE(ahead.take(1, std::nullopt), nullptr);
    stop.request(2);
    EXPECT_THROW(ahead.take(2, 3), Stopped);
    EXPECT_THROW(ahead.take(3, std::nullopt), Stopped) << "the frame prepared ahead saw the stop too";
}

}  // namespace
}  // namespace kao
