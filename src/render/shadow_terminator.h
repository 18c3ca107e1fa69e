// Shadow terminator offset (after Hanika, "Hacking the Shadow Terminator", Ray Tracing Gems II,
// 2021): the tessellated facets cut below the smooth surface their vertex normals describe, so a
// shadow ray leaving a facet near the terminator can hit the neighbouring facet and speckle the
// lit side with false shadow. The shadow ray starts instead from the point lifted onto the curved
// surface the vertex normals imply: the barycentric blend of the hit projected onto each vertex's
// tangent plane, only where it lies below that plane. Camera rays and shading keep the hit point.
#pragma once
#include "base/math.h"
#include <algorithm>

namespace kao {

// `p` on triangle (a, b, c) with barycentrics (b0, b1, b2) and vertex normals (na, nb, nc)
// facing the side the ray came from.
inline Vec3f terminator_lift(const Vec3f& p, const Vec3f* v[3], const Vec3f n[3], const float bary[3]) {
    Vec3f lifted(0.0f);
    for (int i = 0; i < 3; ++i) {
        Vec3f t = p - *v[i];
        t -= n[i] * std::min(0.0f, t.dot(n[i]));  // up onto vertex i's tangent plane, if below it
        lifted += (*v[i] + t) * bary[i];
    }
    return lifted;
}

}  // namespace kao
