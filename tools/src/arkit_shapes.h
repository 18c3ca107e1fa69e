// ARKit's blendshape names for the head model's expression shapes, as the tools share them
// (tools/make-arkit-library authors scenes/expressions/arkit/ by them, tools/bench
// --expression-truth compares the library with the model by them): the model's "x_L" / "x_R"
// become "xLeft" / "xRight" (both the subject's own side); browInnerUp and cheekPuff, one each in
// ARKit, sum the model's two halves.
#pragma once
#include "face/head_model.h"
#include <string>
#include <vector>

namespace kao {

// One ARKit name and the model's shapes it sums (each at weight 1).
struct ArkitShape {
    std::string name;
    std::vector<std::string> model_shapes;
};

// Every ARKit name the model has a shape for, in the model's column order (52 of ARKit's names
// less tongueOut for the ICT Face Model).
std::vector<ArkitShape> arkit_shapes(const HeadModel& m);

// The model's expression weights for one ARKit name: 1 at each of its shapes, 0 elsewhere.
Eigen::VectorXd arkit_weights(const HeadModel& m, const ArkitShape& s);

}  // namespace kao
