// A contact sheet: pictures of one size in rows, a fixed number to a row, each with its name
// written under it in a dark band (the expression sheet's grid, inspection/expression_sheet).
// Tile k is at column k % columns of row k / columns; a last row may be short (the rest of it
// is the band's colour).
#pragma once
#include "image/image.h"
#include <string>

namespace kao {

struct ContactSheetLayout {
    int columns = 8;
    int picture_width = 240, picture_height = 260;  // pixels
    int label_height = 40;                          // the band under each picture
    int tile_width() const { return picture_width; }
    int tile_height() const { return picture_height + label_height; }
};

class ContactSheet {
public:
    ContactSheet(size_t tiles, const ContactSheetLayout& layout);

    // Puts `picture` (the layout's picture size) at tile `index` with `label` written under it.
    void place(size_t index, const Image& picture, const std::string& label);
    // The top-left pixel of tile `index`'s picture on the sheet.
    int picture_x(size_t index) const;
    int picture_y(size_t index) const;
    const Image& image() const { return sheet_; }

private:
    ContactSheetLayout layout_;
    size_t tiles_;
    Image sheet_;
};

}  // namespace kao
