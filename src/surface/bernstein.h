// Quartic Bernstein basis values and derivatives at one parameter: the weights that
// BiquarticPatch evaluation combines in u and in w.
#pragma once
#include <array>

namespace kao {

struct QuarticBasis {
    std::array<double, 5> b;    // B_i(t)
    std::array<double, 5> d1;   // dB_i/dt
    std::array<double, 5> d2;   // d2B_i/dt2

    static QuarticBasis at(double t) {
        const double s = 1.0 - t;
        QuarticBasis q;
        q.b = {s * s * s * s, 4 * t * s * s * s, 6 * t * t * s * s, 4 * t * t * t * s, t * t * t * t};
        // Degree-3 and degree-2 bases give the derivatives: d/dt B4_i = 4 (B3_{i-1} - B3_i).
        const std::array<double, 4> c = {s * s * s, 3 * t * s * s, 3 * t * t * s, t * t * t};
        const std::array<double, 3> q2 = {s * s, 2 * t * s, t * t};
        for (int i = 0; i < 5; ++i) {
            q.d1[i] = 4.0 * ((i > 0 ? c[i - 1] : 0.0) - (i < 4 ? c[i] : 0.0));
            q.d2[i] = 12.0 * ((i >= 2 ? q2[i - 2] : 0.0) - 2.0 * (i >= 1 && i <= 3 ? q2[i - 1] : 0.0) +
                              (i <= 2 ? q2[i] : 0.0));
        }
        return q;
    }
};

}  // namespace kao
