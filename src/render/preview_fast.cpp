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

std::vector<std::optional<IrradianceSH>> preview_irradiance(const std::vector<const Emitter*>& emitters) {
    std::vector<std::optional<IrradianceSH>> out;
    for (const Emitter* e : emitters)
        out.push_back(e->seen_by_escaping_rays() ? std::optional<IrradianceSH>(IrradianceSH::of(*e)) : std::nullopt);
    return out;
}

}  // namespace kao
