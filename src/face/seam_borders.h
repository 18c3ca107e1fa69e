// The skin's seams as a patch network joined them [S3.4]: the borders above a span that is an
// opening's lower side (lids, lips), and how many of them the network left open (a seam whose
// two sides still coincide, an opening closed as photographed, is joined). `kao build`'s
// report gives both.
#pragma once
#include "face/face_surface.h"
#include "surface/patch_network.h"

namespace kao {

struct SeamBorders {
    int seams = 0;  // borders on an opening's seam
    int open = 0;   // of them, the ones the network did not join
};

// `net`: the network of `s`'s patches (the skin's first, span (ku, kw) at ku + spans_u * kw).
SeamBorders seam_borders(const FaceSurface& s, const PatchNetwork& net);

}  // namespace kao
