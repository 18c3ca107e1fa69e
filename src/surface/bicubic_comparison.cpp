// Bicubic comparison: the Ferguson patch's Bezier net from corner data, then degree elevation.
#include "surface/bicubic_comparison.h"

namespace kao {

BiquarticPatch bicubic_comparison(const BiquarticPatch& patch) {
    // The quartic's corner derivative is 4 (next - corner) along its net. The cubic net's corner
    // (ci, cj) neighbours step a third of that derivative inward; with zero twist the diagonal
    // neighbour takes both steps. Reading only border control points keeps shared borders exact.
    std::array<Vec3d, 16> net;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            const int qi = 4 * i, qj = 4 * j, qi_in = i == 0 ? 1 : 3, qj_in = j == 0 ? 1 : 3;
            const Vec3d& corner = patch.cp(qi, qj);
            const Vec3d du = (patch.cp(qi_in, qj) - corner) * (4.0 / 3.0);
            const Vec3d dw = (patch.cp(qi, qj_in) - corner) * (4.0 / 3.0);
            const int ci = 3 * i, cj = 3 * j, ci_in = i == 0 ? 1 : 2, cj_in = j == 0 ? 1 : 2;
            net[size_t(ci + 4 * cj)] = corner;
            net[size_t(ci_in + 4 * cj)] = corner + du;
            net[size_t(ci + 4 * cj_in)] = corner + dw;
            net[size_t(ci_in + 4 * cj_in)] = corner + du + dw;
        }
    return BiquarticPatch::from_bicubic(net);
}

}  // namespace kao
