// The contact sheet's grid (inspection/contact_sheet): its size for the number of tiles, each
// picture at its tile, and each name written in the band under its own picture, long names
// shrunk to the tile's width rather than spilling into the next tile.
#include "inspection/contact_sheet.h"
#include "inspection/image_text.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

Image flat(int w, int h, const Vec3f& c) {
    Image img{w, h, std::vector<float>(size_t(w) * size_t(h) * 3)};
    for (size_t i = 0; i < img.rgb.size(); i += 3) {
        img.rgb[i] = c.x;
        img.rgb[i + 1] = c.y;
        img.rgb[i + 2] = c.z;
    }
    return img;
}

// Pixels of the sheet's rectangle [x0, x0 + w) x [y0, y0 + h) brighter than `level` on the green channel.
size_t bright_pixels(const Image& img, int x0, int y0, int w, int h, float level) {
    size_t n = 0;
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x) n += img.texel(x, y).y > level;
    return n;
}

const ContactSheetLayout kSmall{3, 60, 50, 20};  // 3 to a row, 60x50 pictures, 20 px bands

TEST(ContactSheet, HasTheGridsSizeForTheNumberOfTiles) {
    for (const auto& [tiles, rows] : {std::pair<size_t, int>{1, 1}, {3, 1}, {4, 2}, {7, 3}}) {
        const ContactSheet sheet(tiles, kSmall);
        EXPECT_EQ(sheet.image().width, 3 * 60) << tiles;
        EXPECT_EQ(sheet.image().height, rows * 70) << tiles;
    }
}

TEST(ContactSheet, PutsEachPictureAtItsTileAndItsNameUnderIt) {
    ContactSheet sheet(5, kSmall);
    sheet.place(4, flat(60, 50, Vec3f(0.0f, 0.5f, 0.0f)), "jawOpen");  // row 1, column 1
    const Image& img = sheet.image();
    EXPECT_EQ(sheet.picture_x(4), 60);
    EXPECT_EQ(sheet.picture_y(4), 70);
    EXPECT_EQ(bright_pixels(img, 60, 70, 60, 50, 0.4f), 60u * 50u);      // the picture, all of it
    EXPECT_EQ(bright_pixels(img, 0, 0, 180, 70, 0.1f), 0u);              // nothing on the first row
    const size_t text = bright_pixels(img, 60, 120, 60, 20, 0.3f);       // its band: the name
    EXPECT_GT(text, 20u);
    EXPECT_LT(text, 60u * 20u / 2);
    EXPECT_EQ(bright_pixels(img, 0, 120, 60, 20, 0.1f) + bright_pixels(img, 120, 120, 60, 20, 0.1f), 0u);
}

TEST(ContactSheet, ShrinksALongNameToItsTile) {
    ContactSheet sheet(3, kSmall);
    sheet.place(1, flat(60, 50, Vec3f(0.0f)), "mouthLowerDownRight");
    const Image& img = sheet.image();
    EXPECT_GT(bright_pixels(img, 60, 50, 60, 20, 0.3f), 10u);
    EXPECT_EQ(bright_pixels(img, 0, 50, 60, 20, 0.05f) + bright_pixels(img, 120, 50, 60, 20, 0.05f), 0u);
}

TEST(ContactSheet, RefusesAPictureOfAnotherSize) {
    ContactSheet sheet(2, kSmall);
    EXPECT_THROW(sheet.place(0, flat(50, 50, Vec3f(0.0f)), "x"), std::exception);
    EXPECT_THROW(sheet.place(2, flat(60, 50, Vec3f(0.0f)), "x"), std::exception);
}

}  // namespace
}  // namespace kao
