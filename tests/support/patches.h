// Test support: patch networks with known shapes, shared by the surface, tessellate and render
// tests.
#pragma once
#include "surface/biquartic_patch.h"
#include "surface/patch_network.h"
#include <random>
#include <vector>

namespace kao::test {

// A patch with random control points in [-1, 1]^3 (reproducible from the seed).
inline BiquarticPatch random_patch(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    BiquarticPatch::Net net;
    for (auto& p : net) p = Vec3d(d(rng), d(rng), d(rng));
    return BiquarticPatch(net);
}

// A closed ring (torus-like) of n_major x n_minor bi-quartic patches joined C2: the tensor
// product of two closed C2 quartic chains, as tools/make-demo-shot builds the demo's ring.
std::vector<BiquarticPatch> ring_patches(int n_major, int n_minor, double R = 1.0, double r = 0.35);

}  // namespace kao::test
