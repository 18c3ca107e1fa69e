// Test support for the emitters: a Monte Carlo estimate of the irradiance an emitter gives a
// point, as the integrator would compute it unshadowed (sum of weight * cos over the samples
// above the surface, divided by their count), with its standard error.
#pragma once
#include "render/emitter.h"
#include <gtest/gtest.h>
#include <cstdint>
#include <random>

namespace kao::test {

struct Estimate {
    double mean = 0;
    double std_error = 0;
};

// A float uniform in [0, 1) (24 random bits: never 1, unlike some std::uniform_real_distribution).
float uniform01(std::mt19937& rng);

// `count` samples with uniform random 2D points from a fixed seed; the red channel of the
// weight (the tests use grey lights).
Estimate estimate_irradiance(const Emitter& e, const Vec3f& p, const Vec3f& n, int count, uint32_t seed = 1);

// Whether the estimate agrees with `expected` within four standard errors (plus float rounding,
// 1e-6 of it), and is tight: that band is at most `relative` of `expected`.
::testing::AssertionResult agrees(const Estimate& e, double expected, double relative);

}  // namespace kao::test
