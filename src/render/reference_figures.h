// The reference-mesh figures of `kao build --reference-mesh`: how far a reference (e.g. a
// scanned head) lies from the built skin, along the reference's normals (render/surface_distance),
// over the part of the reference's outer skin that the face region covers: its points whose
// nearest hit is on a skin patch from the hairline (tr) to the chin (me), within 70 degrees of
// the midline. In fractions of the face width.
#pragma once
#include "base/math.h"
#include "surface/patch_network.h"
#include "surface/spline_surface.h"
#include <cstddef>
#include <vector>

namespace kao {

struct ReferenceFigures {
    double mean = 0, p95 = 0;  // of the distances over the face width
    size_t points = 0;         // the reference points that counted
};

// The reference as a triangle mesh (world positions, unit normals, 3 indices a triangle);
// `fine`: the skin's spline (its spans name the patches); `skin`: its patches as photographed
// (span (ku, kw) at ku + spans_u * kw), the surface the photographed head, and so the reference, is.
ReferenceFigures reference_figures(const std::vector<Vec3f>& positions, const std::vector<Vec3f>& normals,
                                   const std::vector<uint32_t>& indices, const SplineSurface& fine,
                                   const PatchNetwork& skin, double face_width);

}  // namespace kao
