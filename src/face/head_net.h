// The fitted head as the face's global shape [S3.1, FACE-PRIOR]: the fine control net of the face
// layout whose surface comes closest, in least squares, to a fitted head's vertices at their chart
// (u, w), with a bending term (second differences of the control net around the head and down it)
// that carries the shape over what the model does not cover: the openings, the ears' place, the
// crown around its pole. The crown's pole is held at the vertex landmark. The chart and the knots
// are the same for every face, so the normal equations are factored once per fitter and a face
// costs three back-substitutions.
#pragma once
#include "face/head_fit.h"
#include "surface/spline_surface.h"
#include <Eigen/Sparse>
#include <memory>
#include <string>
#include <vector>

namespace kao {

class HeadNetFitter {
public:
    // `chart[v]` is vertex v's (u, w) where `charted[v]`; `bending` weighs the smoothness term
    // against one vertex's squared distance. The layout's landmarks off the seams (`landmarks`)
    // are rows too, each weighing `landmark_weight` vertices: the net then comes close to the
    // feature points itself, smoothly, and S3.2's exact local solves are left with little.
    HeadNetFitter(const std::vector<Vec2d>& chart, const std::vector<char>& charted, double bending = kDefaultBending,
                  double landmark_weight = kDefaultLandmarkWeight);

    // The landmarks the fit takes targets for, in the order `fit` wants them.
    const std::vector<std::string>& landmarks() const { return landmark_names_; }
    // The net through `vertices` (indexed like the chart) and `landmark_targets` (one per
    // landmarks()), its pole at `pole`.
    SplineSurface fit(const std::vector<Vec3d>& vertices, const Vec3d& pole, const std::vector<Vec3d>& landmark_targets) const;

    static constexpr double kDefaultBending = 5.0;
    static constexpr double kDefaultLandmarkWeight = 20.0;

private:
    struct Row {
        int vertex;  // a model vertex, or -1 - k for landmark k
        std::vector<std::pair<int, double>> unknowns;  // (unknown index, basis weight)
        double pole = 0;                                // the pole's share of the row
        double root_weight = 1;                         // the row's weight's square root
    };
    SplineSurface grid_;  // the fine knots (all control points at the origin)
    std::vector<Row> rows_;
    Eigen::SparseMatrix<double> bending_pole_;  // the bending term's column of the pole
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
    int unknowns_ = 0;
    std::vector<std::string> landmark_names_;
};

// The fitted head's net: each landmark's target is the feature point on its known axes and the
// fitted head on the rest; the pole is the vertex landmark "v" (the feature point when fully known).
SplineSurface fitted_head_net(const HeadModel& model, const FittedHead& fit, const std::vector<FeaturePoint>& points);

}  // namespace kao
