// FrameRenderer's sampling seed (RenderSettings::sample_seed): 0, what every shot file renders
// with, leaves the frame as the frame number alone seeds it; another seed moves the pixels'
// samples (an independent image of the same frame: tools/bench --vs-cycles' references), with the
// same picture on average.
#include "batch/shot_binding.h"
#include "io/shot_file.h"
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

}  // namespace
}  // namespace kao
