// Seam borders: each skin border above a seam span, and whether the network shares it.
#include "face/seam_borders.h"

namespace kao {

SeamBorders seam_borders(const FaceSurface& s, const PatchNetwork& net) {
    SeamBorders b;
    const int su = s.fine.u().spans();
    for (int kw = 1; kw < s.fine.w().spans(); ++kw)
        for (int ku = 0; ku < su; ++ku)
            if (is_seam_border(s.openings, s.fine, ku, kw)) {
                ++b.seams;
                b.open += !net.borders()[net.border_of(uint32_t(ku + su * kw), PatchEdge::W0)].shared;
            }
    return b;
}

}  // namespace kao
