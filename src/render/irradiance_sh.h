// IrradianceSH: the irradiance a light that escaping rays see (sky, lat-long environment) gives a
// surface of any normal, unshadowed, as nine spherical-harmonic coefficients (bands 0 to 2) of
// its radiance convolved with the clamped cosine (Ramamoorthi and Hanrahan, "An Efficient
// Representation for Irradiance Environment Maps", 2001). Bands 0-2 hold the cosine kernel to
// within a few percent, so E(n) is smooth, noiseless and a few dozen multiplies. The fast
// preview lights diffuse surfaces with it in place of the environment's sampled shadow rays
// (render/preview_fast.h); the full render never uses it.
#pragma once
#include "render/emitter.h"
#include <array>

namespace kao {

struct IrradianceSH {
    // E's, already convolved: E(n) = sum c_k Y_k(n) (zero: no light; Imath's vectors start
    // uninitialised, hence the explicit zeros)
    std::array<Vec3f, 9> coefficients{Vec3f(0.0f), Vec3f(0.0f), Vec3f(0.0f), Vec3f(0.0f), Vec3f(0.0f),
                                      Vec3f(0.0f), Vec3f(0.0f), Vec3f(0.0f), Vec3f(0.0f)};

    // The emitter's escaped radiance projected by quadrature over `rows` x 2 `rows` directions
    // (cell centres in theta and phi, weighted by their solid angle).
    static IrradianceSH of(const Emitter& light, int rows = 64);
    // Irradiance at a surface with unit normal n (watts per square metre per radiance unit: a
    // constant radiance L gives pi L).
    Vec3f at(const Vec3f& n) const;
};

}  // namespace kao
