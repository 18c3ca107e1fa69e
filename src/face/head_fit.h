// The head-model fit [S4.3 extended]: the similarity (s, R, t), identity coefficients c and
// expression weights e of the HeadModel that best explain a face's reconstructed feature points
// on the axes its photos give, with the model's prior as the regulariser:
//   min  sum_k |mask_k (s R X_k(c, e) + t - P_k)|^2 / sigma^2 + |c|^2 + |e / sigma_e|^2,  0 <= e <= 1
// plus, with the photos' outlines, each outline sample's pull, across the photo's edge, on the
// head's vertex outermost across it near the sample (re-chosen every iteration, ICP-style).
// (X_k: landmark k on the model; sigma: the landmarks' noise in model units, times s). It
// alternates a weighted Umeyama similarity (the unknown axes of one-photo points filled with the
// current model's prediction) and a linear solve for (c, e) with e's bounds held by an active set;
// fixed iteration counts, no random start: the same points give the same head, bit for bit.
#pragma once
#include "face/head_model.h"
#include "face/head_outline.h"
#include "face/photo_reconstruction.h"
#include <string>
#include <vector>

namespace kao {

struct HeadFitOptions {
    int identity_modes = 60;       // the first modes fitted (the rest stay 0)
    double landmark_sigma_cm = 0.25;  // the landmarks' placement noise, in the model's units
    double expression_sigma = 0.5;    // the prior's spread of an expression weight
    int iterations = 12;
    double outline_sigma_cm = 0.1;  // the photos' outlines' noise, model units
    double outline_band_cm = 1.0;   // the band along the edge a sample's outermost vertex is sought in
    double warning_cm = 3.0;  // a residual above this (model units) is reported
    // The expression shapes a neutral photo may show (closed eyes, a parted or pressed mouth).
    std::vector<std::string> expressions = {"eyeBlink_L", "eyeBlink_R", "eyeWide_L", "eyeWide_R",
                                            "eyeSquint_L", "eyeSquint_R", "jawOpen", "mouthClose",
                                            "mouthSmile_L", "mouthSmile_R", "browInnerUp_L",
                                            "browInnerUp_R", "browDown_L", "browDown_R"};
};

struct LandmarkResidual {
    std::string name;
    double distance = 0;  // over the point's known axes, world units
};

// Where the fitted head meets a photo's outline: the model vertex that is outermost across the
// sample's edge, and the edge as a plane in world units: normal . x = offset (normal in the
// photo's plane, outward).
struct OutlineContact {
    int vertex = 0;
    Vec3d normal{0.0};
    double offset = 0;
};

struct FittedHead {
    double scale = 1;
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // model -> world
    Vec3d translation{0.0};
    Eigen::VectorXd identity, expression;  // c (identity_modes), e (per HeadModel expression)
    std::vector<Vec3d> vertices;           // the fitted head in world units, per model vertex
    std::vector<LandmarkResidual> residuals;  // largest first
    std::vector<OutlineContact> outline_contacts;  // the fitted head's, one per outline sample used
    // A warning naming the worst points when any residual is larger than the model can explain
    // (HeadFitOptions::warning_cm: left and right swapped, a point on the wrong photo).
    std::vector<std::string> warnings;

    Vec3d to_world(const Vec3d& model_point) const;
};

// Throws InputError("", "", ...) when fewer than four feature points are on both photos.
// With `outline`, the photos' silhouettes pull the head's outermost vertices too (outline_samples).
FittedHead fit_head(const HeadModel& model, const std::vector<FeaturePoint>& points,
                    const std::vector<OutlineSample>& outline = {}, const HeadFitOptions& options = {});

}  // namespace kao
