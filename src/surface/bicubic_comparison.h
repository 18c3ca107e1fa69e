// The bicubic comparison surface [S3.5, Fig. 12]: the paper's argument for bi-quartic patches is
// that the same build with tangent-continuous bicubic patches looks less smooth. This makes that
// bicubic patch from a bi-quartic one, so the two can be rendered side by side.
#pragma once
#include "surface/biquartic_patch.h"

namespace kao {

// The bicubic Ferguson (Hermite) patch through the patch's four corners with its corner u and w
// first derivatives and zero twists, degree-elevated (exactly) back to a BiquarticPatch.
// Its borders depend only on that border's two corners and their derivatives along it, and its
// cross-border derivative only on the two corners' cross derivatives, so over a C2 network the
// results share every border and tangent plane (G1) but their curvature jumps across borders.
BiquarticPatch bicubic_comparison(const BiquarticPatch& patch);

}  // namespace kao
