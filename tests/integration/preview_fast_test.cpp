// The fast preview (kao render --preview-fast, render/preview_fast.h): its frames are the same to
// the bit on one thread and on two, its image stays within a stated relative RMSE of the same
// frame rendered normally at 16 samples and holds the same light in all (a black or unlit
// preview would be far outside both), and the option's conflict is exit code 2 before anything
// is built.
#include "batch/shot_binding.h"
#include "io/shot_file.h"
#include "render/film_difference.h"
#include "render/preview_fast.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <cmath>
#include <cstring>

namespace kao {
namespace {

TEST(PreviewFast, FramesAreDeterministicAndCloseToTheFullRender) {
    DecodedPhotos photos;
    Shot shot = load_shot(std::string(KAO_SOURCE_DIR) + "/scenes/demo/face.json", photos);
    shot.format.width = 192;
    shot.format.height = 108;
    shot.settings.samples = 16;
    const ShotBinding bound = bind_shot(shot, photos);  // binds by reference: the settings below are seen
    const FrameResult full = bound.renderer()->render(50);
    make_preview_fast(shot.settings);
    FrameResult one, two;
    {
        const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 1);
        one = bound.renderer()->render(50);
    }
    {
        const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
        two = bound.renderer()->render(50);
    }
    ASSERT_EQ(one.film.rgba.size(), two.film.rgba.size());
    EXPECT_EQ(std::memcmp(one.film.rgba.data(), two.film.rgba.data(), one.film.rgba.size() * sizeof(float)), 0);
    EXPECT_EQ(std::memcmp(one.film.depth.data(), two.film.depth.data(), one.film.depth.size() * sizeof(float)), 0);
    EXPECT_LT(one.triangles, full.triangles);  // coarser dicing
    EXPECT_EQ(one.stats.pixel_centre.rays, 0u);  // the sample's own hit gives the data AOVs
    EXPECT_EQ(one.stats.camera.rays + one.stats.culled.rays, one.film.pixels());  // one ray a pixel, or none
    EXPECT_GT(one.stats.culled.rays, 0u);  // beside the head's box
    EXPECT_EQ(one.stats.environment.rays, 0u);  // the environment is its irradiance
    EXPECT_GT(one.stats.shadow.rays, 0u);       // the key light still casts its shadows
    // The key light's one shadow sample and the environment's missing shadows: measured 0.12 at
    // 960x540 (tools/bench --preview; 0.37 when the environment had one sampled ray); a black
    // frame is 1.
    const double rmse = relative_rmse(one.film, full.film);
    EXPECT_LT(rmse, 0.2) << "relative RMSE " << rmse;
    EXPECT_GT(rmse, 0.0);
    // The noise averages out: the frame's light is the full render's, within 3% (a light lost or
    // weighted twice would be far outside).
    double preview_sum = 0, full_sum = 0;
    for (size_t i = 0; i < full.film.pixels(); ++i)
        for (size_t c = 0; c < 3; ++c) {
            preview_sum += one.film.rgba[4 * i + c];
            full_sum += full.film.rgba[4 * i + c];
        }
    EXPECT_NEAR(preview_sum / full_sum, 1.0, 0.03);
    // Depth is from the centre ray in both: equal wherever both see the face.
    size_t both = 0, close = 0;
    for (size_t i = 0; i < full.film.depth.size(); ++i) {
        if (std::isinf(full.film.depth[i]) || std::isinf(one.film.depth[i])) continue;
        ++both;
        close += std::abs(full.film.depth[i] - one.film.depth[i]) < 0.02f * full.film.depth[i];
    }
    EXPECT_GT(both, full.film.pixels() / 10);
    EXPECT_GT(close, both * 95 / 100);
}

TEST(PreviewFast, MoreSamplesThanOneIsExitCode2) {
    const test::ScratchDir dir("kao_preview_fast");
    const std::string shot = std::string(KAO_SOURCE_DIR) + "/scenes/demo/face.json";
    for (const char* command : {"render", "check"}) {
        const test::ToolRun r = test::run_tool(
            KAO_BINARY, std::string(command) + " " + shot + " --preview-fast --samples 4 --out " + (dir / "f.####.exr").string(), dir);
        EXPECT_EQ(r.code, 2) << command;
        EXPECT_NE(r.err.find("--preview-fast"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("--samples 4"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "f.0001.exr"));
}

}  // namespace
}  // namespace kao
