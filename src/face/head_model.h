// HeadModel: a linear morphable model of the human head (the ICT Face Model, scenes/head-model)
// as the face build uses it: X(c, e) = neutral + sum_i c_i identity_i + sum_j e_j expression_j
// over the model's vertices, each identity mode at one standard deviation (c_i ~ N(0, 1)),
// expression shapes at full weight (e_j in [0, 1]); where each of kao's landmarks sits on it (a
// weighted mean of vertices: the correspondence table, made once by tools/make-head-landmarks);
// and the chart: each model vertex's (u, w) on kao's face layout (made once by
// tools/make-head-chart), or none for the vertices kao's surface does not cover (the ears, the
// shoulders below the neck's end). Units are the model's (centimetres); +Y up, +Z forward, +X the
// subject's left, as kao's photos are.
#pragma once
#include "base/math.h"
#include <Eigen/Dense>
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace kao {

class HeadNetFitter;

// The model's openings (face/head_openings): vertex loops of its mesh's boundary.
struct HeadOpenings {
    std::vector<int> eye[2];  // the subject's left, then right eye: the lid margins
    std::vector<int> mouth;   // the lips' inner line
};

// A landmark's place on the model: sum_k weight_k * vertex_k.
struct ModelPoint {
    std::vector<int> vertices;
    std::vector<double> weights;
};

struct HeadModel {
    int vertex_count = 0;
    Eigen::VectorXd neutral;                   // 3 * vertex_count: x0 y0 z0 x1 ...
    Eigen::MatrixXf identity;                  // 3 * vertex_count rows, one column per mode
    Eigen::MatrixXf expression;                // 3 * vertex_count rows, one column per shape
    std::vector<std::string> expression_names; // in column order (the model's _L/_R names)
    std::vector<std::array<int, 3>> triangles;
    std::map<std::string, ModelPoint> landmarks;
    std::vector<Vec2d> chart;                  // per vertex: (u, w) on the face layout
    std::vector<char> charted;                 // per vertex: 1 where `chart` holds
    HeadOpenings openings;                     // found when the model is loaded
    // The chart's least-squares net (face/head_net), factored once when the model is loaded.
    std::shared_ptr<const HeadNetFitter> net_fitter;

    Vec3d vertex(const Eigen::VectorXd& shape, int v) const {
        return Vec3d(shape[3 * v], shape[3 * v + 1], shape[3 * v + 2]);
    }
    // The head for identity coefficients `c` (the first c.size() modes) and expression weights
    // `e` (indexed like `expression_names`; may be empty).
    Eigen::VectorXd shape(const Eigen::VectorXd& c, const Eigen::VectorXd& e) const;
    // A landmark's point on a shape.
    Vec3d landmark(const Eigen::VectorXd& shape, const std::string& name) const;
    // The column of the named expression shape, or -1.
    int expression_index(const std::string& name) const;
};

}  // namespace kao
