// Test support: the closed C2 ring (see patches.h).
#include "support/patches.h"
#include <cmath>

namespace kao::test {

namespace {
// Closed chain of quartic segments from free points J_k (junctions) and M_k (middles); the C2
// conditions fix b1 and b3 (tools/make-demo-shot explains).
std::vector<Vec2d> chain(int n, double s) {
    std::vector<Vec2d> J(n), M(n), out;
    for (int k = 0; k < n; ++k) {
        const double a0 = 2 * kPi * k / n, a1 = 2 * kPi * (k + 0.5) / n;
        J[k] = Vec2d(std::cos(a0), std::sin(a0));
        M[k] = Vec2d(std::cos(a1), std::sin(a1)) * s;
    }
    for (int k = 0; k < n; ++k) {
        const int kp = (k + n - 1) % n, kn = (k + 1) % n;
        out.push_back(J[k]);
        out.push_back(J[k] + (M[k] - M[kp]) * 0.25);
        out.push_back(M[k]);
        out.push_back(J[kn] - (M[kn] - M[k]) * 0.25);
    }
    return out;
}
}  // namespace

std::vector<BiquarticPatch> ring_patches(int n_major, int n_minor, double R, double r) {
    const std::vector<Vec2d> C = chain(n_major, 1.08), D = chain(n_minor, 1.1);
    auto point = [&](int a, int b) {
        const Vec2d c = C[a % C.size()], d = D[b % D.size()];
        const double rho = R + r * d.x;
        return Vec3d(rho * c.x, r * d.y, rho * c.y);
    };
    std::vector<BiquarticPatch> patches;
    for (int pw = 0; pw < n_minor; ++pw) {
        for (int pu = 0; pu < n_major; ++pu) {
            BiquarticPatch p;
            for (int j = 0; j < 5; ++j)
                for (int i = 0; i < 5; ++i) p.cp(i, j) = point(4 * pu + i, 4 * pw + j);
            patches.push_back(p);
        }
    }
    return patches;
}

}  // namespace kao::test
