// The normal's turn along a patch's sample rows and columns: the angles between neighbouring
// samples, summed.
#include "tessellate/normal_turn.h"
#include <algorithm>
#include <cmath>

namespace kao {

namespace {

constexpr int kSamples = 5;  // per direction: at the control points' parameters

double angle_between(const Vec3d& a, const Vec3d& b) { return std::atan2(a.cross(b).length(), a.dot(b)); }

}  // namespace

NormalTurn normal_turn(const BiquarticPatch& patch) {
    const double t[kSamples] = {0, 0.25, 0.5, 0.75, 1};
    Vec3d p[kSamples * kSamples], n[kSamples * kSamples];
    patch.evaluate_grid(t, kSamples, t, kSamples, p, n);
    auto at = [](int i, int j) { return i + kSamples * j; };
    NormalTurn turn;
    for (int k = 0; k < kSamples; ++k) {
        double along_u = 0, along_w = 0;  // row w = k/4, column u = k/4
        for (int s = 0; s + 1 < kSamples; ++s) {
            along_u += angle_between(n[at(s, k)], n[at(s + 1, k)]);
            along_w += angle_between(n[at(k, s)], n[at(k, s + 1)]);
        }
        turn.u = std::max(turn.u, along_u);
        turn.w = std::max(turn.w, along_w);
        if (k == 0) turn.edge[int(PatchEdge::W0)] = along_u, turn.edge[int(PatchEdge::U0)] = along_w;
        if (k == kSamples - 1) turn.edge[int(PatchEdge::W1)] = along_u, turn.edge[int(PatchEdge::U1)] = along_w;
    }
    return turn;
}

}  // namespace kao
