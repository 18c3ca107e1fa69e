// Inspection text: ImageBufAlgo::render_text over the Image's own pixels (an ImageBuf wrapping them).
#include "inspection/image_text.h"
#include "base/error.h"
#include <OpenImageIO/imagebufalgo.h>

namespace kao {

namespace {

// The largest size from `size` down to a third of it at which `text` is at most `max_width` wide.
int fitting_size(const std::string& text, int size, int max_width) {
    for (int s = size;; --s) {
        const OIIO::ROI extent = OIIO::ImageBufAlgo::text_size(text, s, kInspectionFont);
        if (!extent.defined())
            throw RenderError(std::string("cannot write text: no font ") + kInspectionFont + " (install fonts-dejavu-core: tools/setup)");
        if (extent.width() <= max_width || s <= size / 3) return s;
    }
}

}  // namespace

void draw_text(Image& img, const std::string& text, int centre_x, int baseline, int size, int max_width,
               const Vec3f& colour) {
    if (text.empty()) return;
    const int s = fitting_size(text, size, max_width);
    OIIO::ImageBuf buf(OIIO::ImageSpec(img.width, img.height, 3, OIIO::TypeDesc::FLOAT), img.rgb.data());
    const float rgb[3] = {colour.x, colour.y, colour.z};
    if (!OIIO::ImageBufAlgo::render_text(buf, centre_x, baseline, text, s, kInspectionFont, rgb,
                                         OIIO::ImageBufAlgo::TextAlignX::Center))
        throw RenderError("cannot write the text \"" + text + "\": " + buf.geterror());
}

}  // namespace kao
