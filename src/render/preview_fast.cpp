// The fast preview's render settings (see preview_fast.h).
#include "render/preview_fast.h"
#include <algorithm>

namespace kao {

void make_preview_fast(RenderSettings& settings) {
    settings.preview_fast = true;
    settings.samples = 1;
    settings.dicing_rate_px = std::max(settings.dicing_rate_px, kPreviewDicingRatePx);
    settings.motion_blur.shutter = 0.0;
    settings.aovs.motion = false;
}

}  // namespace kao
