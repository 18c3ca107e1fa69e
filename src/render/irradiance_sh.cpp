// IrradianceSH: radiance -> 9 SH coefficients -> convolved with the clamped cosine
// (A0 = pi, A1 = 2 pi / 3, A2 = pi / 4).
#include "render/irradiance_sh.h"
#include <cmath>

namespace kao {

namespace {

// The real spherical harmonics of bands 0-2 at unit direction d.
std::array<double, 9> sh_basis(double x, double y, double z) {
    return {0.282095,
            0.488603 * y, 0.488603 * z, 0.488603 * x,
            1.092548 * x * y, 1.092548 * y * z, 0.315392 * (3.0 * z * z - 1.0), 1.092548 * x * z,
            0.546274 * (x * x - y * y)};
}

constexpr double kBandConvolution[9] = {kPi,
                                        2.0 * kPi / 3.0, 2.0 * kPi / 3.0, 2.0 * kPi / 3.0,
                                        kPi / 4.0, kPi / 4.0, kPi / 4.0, kPi / 4.0, kPi / 4.0};

}  // namespace

IrradianceSH IrradianceSH::of(const Emitter& light, int rows) {
    const int cols = 2 * rows;
    std::array<Vec3d, 9> sum;
    sum.fill(Vec3d(0.0));  // Imath's vectors start uninitialised
    for (int i = 0; i < rows; ++i) {
        const double theta = kPi * (i + 0.5) / rows;
        // The cell's solid angle: its band's area over its columns.
        const double area = 2.0 * kPi * (std::cos(kPi * i / rows) - std::cos(kPi * (i + 1) / rows)) / cols;
        for (int j = 0; j < cols; ++j) {
            const double phi = 2.0 * kPi * (j + 0.5) / cols;
            const double x = std::sin(theta) * std::cos(phi), y = std::sin(theta) * std::sin(phi), z = std::cos(theta);
            const Vec3f l = light.escaped(Vec3f(float(x), float(y), float(z)));
            const std::array<double, 9> basis = sh_basis(x, y, z);
            for (int k = 0; k < 9; ++k) sum[size_t(k)] += Vec3d(l.x, l.y, l.z) * (basis[size_t(k)] * area);
        }
    }
    IrradianceSH e;
    for (int k = 0; k < 9; ++k) {
        const Vec3d c = sum[size_t(k)] * kBandConvolution[k];
        e.coefficients[size_t(k)] = Vec3f(float(c.x), float(c.y), float(c.z));
    }
    return e;
}

Vec3f IrradianceSH::at(const Vec3f& n) const {
    const std::array<double, 9> basis = sh_basis(n.x, n.y, n.z);
    Vec3f e(0.0f);
    for (int k = 0; k < 9; ++k) e += coefficients[size_t(k)] * float(basis[size_t(k)]);
    return Vec3f(std::max(0.0f, e.x), std::max(0.0f, e.y), std::max(0.0f, e.z));
}

}  // namespace kao
