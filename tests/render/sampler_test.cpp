// PixelSampler: deterministic, in [0, 1), and stratified (every 16 consecutive samples of a pixel
// put one point in each cell of a 4x4 grid: the Owen-scrambled Sobol (0,2)-net property).
#include "render/sampler.h"
#include <gtest/gtest.h>
#include <set>

namespace kao {
namespace {

TEST(PixelSampler, SameCountersSameNumbers) {
    const PixelSampler a(12, 100, 200), b(12, 100, 200), other_frame(13, 100, 200), other_pixel(12, 101, 200);
    int differ_frame = 0, differ_pixel = 0;
    for (uint32_t s = 0; s < 64; ++s) {
        EXPECT_EQ(a.get_2d(s, 0), b.get_2d(s, 0));
        differ_frame += a.get_2d(s, 0) != other_frame.get_2d(s, 0);
        differ_pixel += a.get_2d(s, 1) != other_pixel.get_2d(s, 1);
    }
    EXPECT_GT(differ_frame, 60);
    EXPECT_GT(differ_pixel, 60);
}

TEST(PixelSampler, SixteenSamplesFillAFourByFourGrid) {
    for (int pixel = 0; pixel < 50; ++pixel) {
        const PixelSampler ps(1, pixel, 3 * pixel);
        for (uint32_t pair = 0; pair < 3; ++pair) {
            std::set<int> cells;
            for (uint32_t s = 0; s < 16; ++s) {
                const Vec2f u = ps.get_2d(s, pair);
                ASSERT_GE(u.x, 0.0f);
                ASSERT_LT(u.x, 1.0f);
                ASSERT_GE(u.y, 0.0f);
                ASSERT_LT(u.y, 1.0f);
                cells.insert(int(u.x * 4) + 4 * int(u.y * 4));
            }
            EXPECT_EQ(cells.size(), 16u) << "pixel " << pixel << " pair " << pair;
        }
    }
}

TEST(PixelSampler, DimensionPairsAreDecorrelated) {
    const PixelSampler ps(5, 7, 9);
    double dot = 0;
    for (uint32_t s = 0; s < 256; ++s) dot += (ps.get_2d(s, 0).x - 0.5) * (ps.get_2d(s, 2).x - 0.5);
    EXPECT_LT(std::abs(dot / 256), 0.02);
}

}  // namespace
}  // namespace kao

namespace kao {
namespace {

TEST(PixelSampler, SobolTableMatchesTheGeneratorMatrix) {
    for (uint32_t i : {0u, 1u, 2u, 3u, 255u, 256u, 65535u, 123456789u, 0xffffffffu, 0x80000001u})
        EXPECT_EQ(sobol_dim1(i), sobol_dim1_slow(i)) << i;
}

}  // namespace
}  // namespace kao
