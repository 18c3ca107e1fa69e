// Expression [S5.1-S5.2]: model-independent deformation data. Angles stay angles (jaw, lids,
// gaze: a FacePose); each moving feature point's displacement is stored as (alpha, beta, gamma)
// against its DerivativeFrame, with the derivative pair chosen by the direction of motion, so the
// same data makes the same expression on any face. Blending is linear in both.
#pragma once
#include "face/face_parameters.h"
#include "face/face_surface.h"
#include <map>
#include <string>
#include <vector>

namespace kao {

struct EncodedDisplacement {
    Vec3d abc;              // alpha, beta, gamma
    bool forward_u = true;  // which derivatives (forward or backward at the node) they refer to
    bool forward_w = true;
};

struct Expression {
    std::string name;
    FacePose pose;  // angles [S5.1]
    std::map<std::string, EncodedDisplacement> points;
    // Control points of the fine grid moved too [S2.4, S5.2] (i around the head, j down from the
    // crown), each against its control_frame (expression/derivative_frame.h): the dense motion of
    // the skin between the feature points, added to the built surface (which the S3 solve made
    // through the points less the motion; a feature point the expression does not list rides on it).
    std::map<std::pair<int, int>, Vec3d> controls;
};

// S5.2 encoding on the authoring face's neutral build: `posed` gives target positions of moving
// feature points (face frame). The build turns the lower face by the jaw after the S3 solve
// (jaw_weight), so each target is turned back by its node's share first: the stored
// displacement is what the jaw alone does not do (exact where the share is 0 or 1).
Expression encode_expression(const std::string& name, const FaceSurface& neutral, const std::map<std::string, Vec3d>& posed,
                             const FacePose& pose, const std::map<std::pair<int, int>, Vec3d>& posed_controls = {});

// An expression and its weight in a frame's blend.
struct WeightedExpression {
    const Expression* expression = nullptr;
    double weight = 1;
};

// A weighted sum of expressions as one expression: angles, feature points' and control points'
// (alpha, beta, gamma) summed (decoding is linear, so applying it is applying the parts
// together). A point's derivative side is the first part's that moves it: the S3 surface is C2
// at its nodes, so both sides' frames agree there, and a seam landmark keeps its own side.
Expression mixed_expression(const std::string& name, const std::vector<WeightedExpression>& parts);

// The blend's pose: the weighted sum of the angles.
FacePose blended_pose(const std::vector<WeightedExpression>& blend);

// The feature points posed by the blend: a point some expression moves goes to its neutral
// position plus the weighted sum of its decoded displacements, all three axes known; every other
// point stays as `photographed` gives it, so a blend of weight 0 rebuilds the neutral face bit
// for bit. (The jaw and the other angles act in the rebuild: FaceBuildInput::pose.)
std::vector<FeaturePoint> posed_points(const FaceSurface& neutral, const std::vector<FeaturePoint>& photographed,
                                       const std::vector<WeightedExpression>& blend);

// The blend's dense motion of the fine grid's control points, decoded on `neutral` (i + nu * j;
// empty when no expression of the blend moves control points): FaceBuildInput::skin_motion.
std::vector<Vec3d> skin_motion(const FaceSurface& neutral, const std::vector<WeightedExpression>& blend);

// The whole rebuild input for a frame: the neutral build's input with the posed points and pose.
FaceBuildInput posed_input(const FaceBuildInput& neutral_input, const FaceSurface& neutral,
                           const std::vector<WeightedExpression>& blend);

}  // namespace kao
