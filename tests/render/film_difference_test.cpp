// relative_rmse: zero for equal films, one for a black film against a lit one, the norm ratio
// in between, only the display window counted, films of other windows refused.
#include "render/film_difference.h"
#include "base/error.h"
#include <gtest/gtest.h>
#include <cmath>

namespace kao {
namespace {

TEST(FilmDifference, RelativeRmseOverTheDisplayWindow) {
    Film ref(4, 2, -1, 0, 2, 2);  // a pixel of overscan each side
    for (size_t i = 0; i < ref.pixels(); ++i)
        for (size_t c = 0; c < 3; ++c) ref.rgba[4 * i + c] = 0.5f;
    EXPECT_EQ(relative_rmse(ref, ref), 0.0);
    Film black = ref;
    for (float& v : black.rgba) v = 0.0f;
    EXPECT_DOUBLE_EQ(relative_rmse(black, ref), 1.0);
    Film brighter = ref;
    for (size_t i = 0; i < brighter.pixels(); ++i) brighter.rgba[4 * i] = 1.0f;  // red doubled
    EXPECT_NEAR(relative_rmse(brighter, ref), std::sqrt(1.0 / 3.0), 1e-12);
    Film overscan_only = ref;
    overscan_only.rgba[4 * overscan_only.index(0, 0)] = 9.0f;  // outside the display window
    overscan_only.rgba[4 * overscan_only.index(0, 0) + 3] = 9.0f;  // and alpha is not counted
    overscan_only.rgba[4 * overscan_only.index(1, 0) + 3] = 9.0f;
    EXPECT_EQ(relative_rmse(overscan_only, ref), 0.0);
    EXPECT_THROW(relative_rmse(Film(2, 2), ref), RenderError);
}

}  // namespace
}  // namespace kao
