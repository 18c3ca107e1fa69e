// Flatness bounds from the control net's second differences and the projection's stretch.
#include "tessellate/flatness.h"
#include <algorithm>
#include <cmath>

namespace kao {

double pixels_per_unit_bound(const Vec3d* points, size_t count, const DicingCamera& cam) {
    // A displacement d at camera point c moves the raster point by f/depth (d_xy + c_xy/depth d_z)
    // (vertical pixels scaled by the aspect): at most f |d| |c| / depth^2. Over the hull, the
    // smallest depth and the longest |c| of its points bound it.
    double min_depth = 1e300, max_distance = 0;
    for (size_t k = 0; k < count; ++k) {
        const Vec3d c = transform_point(cam.world_to_camera, points[k]);
        if (-c.z <= cam.near) return 0;
        min_depth = std::min(min_depth, -c.z);
        max_distance = std::max(max_distance, c.length());
    }
    return cam.focal_px * std::max(1.0, cam.pixel_aspect) * max_distance / (min_depth * min_depth);
}

double curve_bend(const std::array<Vec3d, 5>& c) {
    double worst = 0;
    for (int k = 0; k + 2 < 5; ++k) worst = std::max(worst, (c[k + 2] - 2.0 * c[k + 1] + c[k]).length());
    return 12.0 * worst;
}

PatchBend patch_bend(const BiquarticPatch& p) {
    // Puu's net is 12 times the second differences along u (3 x 5), Pww's along w (5 x 3), Puw's
    // 16 times the mixed first differences (4 x 4).
    PatchBend b;
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i + 2 < 5; ++i) {
            b.uu = std::max(b.uu, (p.cp(i + 2, j) - 2.0 * p.cp(i + 1, j) + p.cp(i, j)).length());
            b.ww = std::max(b.ww, (p.cp(j, i + 2) - 2.0 * p.cp(j, i + 1) + p.cp(j, i)).length());
        }
    for (int j = 0; j + 1 < 5; ++j)
        for (int i = 0; i + 1 < 5; ++i)
            b.uw = std::max(b.uw, (p.cp(i + 1, j + 1) - p.cp(i, j + 1) - p.cp(i + 1, j) + p.cp(i, j)).length());
    b.uu *= 12.0;
    b.ww *= 12.0;
    b.uw *= 16.0;
    return b;
}

int flat_segments(double bend_px, double tolerance_px) {
    const double n = std::ceil(std::sqrt(std::max(0.0, bend_px) / (8.0 * tolerance_px)));
    return int(std::clamp(n, 1.0, 1e6));
}

std::pair<int, int> flat_grid(const PatchBend& b, double tolerance_px) {
    // Half the tolerance to each direction, then both grown alike until the twist fits too.
    double nu = std::max(1.0, std::sqrt(b.uu / (4.0 * tolerance_px)));
    double nw = std::max(1.0, std::sqrt(b.ww / (4.0 * tolerance_px)));
    const double error = (b.uu / (nu * nu) + 2.0 * b.uw / (nu * nw) + b.ww / (nw * nw)) / 8.0;
    if (error > tolerance_px) {
        const double grow = std::sqrt(error / tolerance_px);
        nu *= grow;
        nw *= grow;
    }
    return {int(std::min(std::ceil(nu - 1e-9), 1e6)), int(std::min(std::ceil(nw - 1e-9), 1e6))};
}

}  // namespace kao
