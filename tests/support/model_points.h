// The head model's own neutral head as a face's feature points: every landmark of kao's table at
// its place on the model, known on all three axes (the tests of the head fit, its net and the
// insides it gives build on it).
#pragma once
#include "face/photo_reconstruction.h"
#include <vector>

namespace kao::test {

std::vector<FeaturePoint> model_neutral_points();

}  // namespace kao::test
