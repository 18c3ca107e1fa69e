// Contact sheet: pictures copied into their tiles, the names written under them.
#include "inspection/contact_sheet.h"
#include "base/error.h"
#include "inspection/image_text.h"
#include <algorithm>

namespace kao {

namespace {

const Vec3f kBandColour(0.012f, 0.012f, 0.012f), kLabelColour(0.9f, 0.9f, 0.9f);  // scene-linear

}  // namespace

ContactSheet::ContactSheet(size_t tiles, const ContactSheetLayout& layout) : layout_(layout), tiles_(tiles) {
    const size_t rows = (tiles + size_t(layout.columns) - 1) / size_t(layout.columns);
    sheet_.width = layout.columns * layout.tile_width();
    sheet_.height = int(rows) * layout.tile_height();
    sheet_.rgb.resize(size_t(sheet_.width) * size_t(sheet_.height) * 3);
    for (size_t i = 0; i < sheet_.rgb.size(); i += 3) std::copy_n(&kBandColour.x, 3, &sheet_.rgb[i]);
}

int ContactSheet::picture_x(size_t index) const { return int(index % size_t(layout_.columns)) * layout_.tile_width(); }
int ContactSheet::picture_y(size_t index) const { return int(index / size_t(layout_.columns)) * layout_.tile_height(); }

void ContactSheet::place(size_t index, const Image& picture, const std::string& label) {
    if (index >= tiles_ || picture.width != layout_.picture_width || picture.height != layout_.picture_height)
        throw RenderError("contact sheet: tile " + std::to_string(index) + " does not fit the sheet's layout");
    const int x0 = picture_x(index), y0 = picture_y(index);
    for (int y = 0; y < picture.height; ++y)
        std::copy_n(&picture.rgb[3 * size_t(y) * size_t(picture.width)], 3 * size_t(picture.width),
                    &sheet_.rgb[3 * (size_t(y0 + y) * size_t(sheet_.width) + size_t(x0))]);
    // The name in the band, a little above its middle's baseline, with a margin each side.
    const int size = layout_.label_height / 2;
    const int baseline = y0 + picture.height + (layout_.label_height + size * 2 / 3) / 2;
    draw_text(sheet_, label, x0 + layout_.picture_width / 2, baseline, size, layout_.picture_width - 8, kLabelColour);
}

}  // namespace kao
