// Deterministic sampling: every random number is a pure function of (frame, pixel, sample,
// dimension) [DESIGN: Determinism]. 2D points are Owen-scrambled Sobol (0,2)-sequence points, the
// scramble seeded by a counter-based hash, so pixels stratify well and nothing depends on threads.
#pragma once
#include "base/math.h"
#include <cstdint>

namespace kao {

// A strong 64-bit mix of one value (splitmix64's finaliser).
inline uint64_t mix64(uint64_t x) {
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    x ^= x >> 31;
    return x;
}

inline uint64_t hash_counter(uint64_t a, uint64_t b = 0, uint64_t c = 0, uint64_t d = 0) {
    return mix64(a ^ mix64(b ^ mix64(c ^ mix64(d + 0x9e3779b97f4a7c15ull))));
}

inline uint32_t reverse_bits(uint32_t x) {
    x = (x << 16) | (x >> 16);
    x = ((x & 0x00ff00ffu) << 8) | ((x & 0xff00ff00u) >> 8);
    x = ((x & 0x0f0f0f0fu) << 4) | ((x & 0xf0f0f0f0u) >> 4);
    x = ((x & 0x33333333u) << 2) | ((x & 0xccccccccu) >> 2);
    x = ((x & 0x55555555u) << 1) | ((x & 0xaaaaaaaau) >> 1);
    return x;
}

// Nested uniform (Owen) scrambling of a 32-bit fixed-point value: a hash-based permutation in
// which each bit is flipped depending only on the bits above it.
inline uint32_t owen_scramble(uint32_t v, uint32_t seed) {
    v = reverse_bits(v);
    v += seed;
    v ^= v * 0x6c50b47cu;
    v ^= v * 0xb82f1e52u;
    v ^= v * 0xc7afe638u;
    v ^= v * 0x8d22f6e6u;
    return reverse_bits(v);
}

// The first two Sobol dimensions: van der Corput and its (0,2)-sequence partner. The second is
// linear over GF(2) in the index bits, so it is a XOR of four byte-table lookups.
inline uint32_t sobol_dim0(uint32_t i) { return reverse_bits(i); }
inline uint32_t sobol_dim1_slow(uint32_t i) {
    uint32_t r = 0;
    for (uint32_t v = 1u << 31; i; i >>= 1, v ^= v >> 1)
        if (i & 1) r ^= v;
    return r;
}
struct SobolDim1Table {
    uint32_t byte[4][256];
    SobolDim1Table() {
        for (int b = 0; b < 4; ++b)
            for (uint32_t v = 0; v < 256; ++v) byte[b][v] = sobol_dim1_slow(v << (8 * b));
    }
};
inline uint32_t sobol_dim1(uint32_t i) {
    static const SobolDim1Table t;
    return t.byte[0][i & 255] ^ t.byte[1][(i >> 8) & 255] ^ t.byte[2][(i >> 16) & 255] ^ t.byte[3][i >> 24];
}

inline float to_unit_float(uint32_t v) {
    return std::min(float(v) * 0x1p-32f, 0x1.fffffep-1f);
}

// The sample stream of one pixel in one frame.
class PixelSampler {
public:
    // Dimension pairs: the pixel position, the shutter time (and a spare), then two per emitter
    // (its own samples, and the shader's samples toward it).
    static constexpr uint32_t kPixelPair = 0, kTimePair = 1, kFirstEmitterPair = 2;

    PixelSampler(int64_t frame_key, int x, int y)
        : seed_(hash_counter(uint64_t(frame_key), uint64_t(x), uint64_t(y))) {}

    // The scrambles of one dimension pair (its index shuffle and each axis's), for drawing many
    // of its points: get_2d(index, scramble(pair)) is get_2d(index, pair).
    struct PairScramble {
        uint32_t shuffle, x, y;
    };
    PairScramble scramble(uint32_t pair) const {
        const uint64_t h = hash_counter(seed_, pair);
        return {uint32_t(h), uint32_t(h >> 32), uint32_t(h >> 32) ^ 0x5bd1e995u};
    }
    static Vec2f get_2d(uint32_t index, const PairScramble& p) {
        const uint32_t shuffled = owen_scramble(index, p.shuffle);
        return Vec2f(to_unit_float(owen_scramble(sobol_dim0(shuffled), p.x)),
                     to_unit_float(owen_scramble(sobol_dim1(shuffled), p.y)));
    }

    // The 2D point for sample `index` of the dimension pair `pair`: each pair is its own
    // scrambled (0,2)-sequence, so any number of pairs stays stratified.
    Vec2f get_2d(uint32_t index, uint32_t pair) const { return get_2d(index, scramble(pair)); }

private:
    uint64_t seed_;
};

}  // namespace kao
