// crop_to_display: a film with overscan cropped to its display window keeps exactly the display
// pixels of every buffer (display (0, 0) is film (-x0, -y0)); a film without overscan is unchanged;
// a display window outside the data window is an error.
#include "image/film_crop.h"
#include "base/error.h"
#include "render/integrator.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

// Each value says where it came from: buffer b, film pixel (x, y), channel c.
float tag(int b, int x, int y, size_t c) { return float(b * 1000000 + y * 1000 + x * 10) + float(c); }

TEST(FilmCrop, KeepsTheDisplayWindowOfEveryBuffer) {
    AovSelection aovs;
    aovs.normal = aovs.motion = aovs.part = true;
    Film film = make_film(Format{20, 10, 1.0}, 15, aovs);  // 3 px and 2 px (rounded 1.5) a side
    ASSERT_EQ(film.x0, -3);
    ASSERT_EQ(film.y0, -2);
    std::vector<std::vector<float>*> buffers{&film.rgba, &film.depth, &film.normal, &film.motion, &film.part};
    for (size_t b = 0; b < buffers.size(); ++b) {
        const size_t per = buffers[b]->size() / film.pixels();
        for (int y = 0; y < film.height; ++y)
            for (int x = 0; x < film.width; ++x)
                for (size_t c = 0; c < per; ++c) (*buffers[b])[film.index(x, y) * per + c] = tag(int(b), x, y, c);
    }
    const Film crop = crop_to_display(film);
    EXPECT_EQ(crop.width, 20);
    EXPECT_EQ(crop.height, 10);
    EXPECT_EQ(crop.x0, 0);
    EXPECT_EQ(crop.y0, 0);
    EXPECT_EQ(crop.display_width, 20);
    EXPECT_TRUE(crop.position.empty() && crop.albedo.empty() && crop.shadow.empty());
    const std::vector<const std::vector<float>*> cropped{&crop.rgba, &crop.depth, &crop.normal, &crop.motion, &crop.part};
    for (size_t b = 0; b < cropped.size(); ++b) {
        const size_t per = buffers[b]->size() / film.pixels();
        ASSERT_EQ(cropped[b]->size(), crop.pixels() * per) << b;
        for (int y = 0; y < crop.height; ++y)
            for (int x = 0; x < crop.width; ++x)
                for (size_t c = 0; c < per; ++c)
                    ASSERT_EQ((*cropped[b])[crop.index(x, y) * per + c], tag(int(b), x + 3, y + 2, c)) << b << " " << x << "," << y;
    }
}

TEST(FilmCrop, WithoutOverscanTheFilmIsUnchanged) {
    Film film(4, 3);
    film.rgba[5] = 0.75f;
    const Film crop = crop_to_display(film);
    EXPECT_EQ(crop.rgba, film.rgba);
    EXPECT_EQ(crop.width, 4);
}

TEST(FilmCrop, DisplayOutsideTheDataWindowThrows) {
    EXPECT_THROW(crop_to_display(Film(4, 3, 1, 0, 4, 3)), RenderError);
    EXPECT_THROW(crop_to_display(Film(4, 3, 0, 0, 5, 3)), RenderError);
}

}  // namespace
}  // namespace kao
