// The fitted head as the face's global shape [S3.1; docs/ARCHITECTURE.md: global shape, step 2]:
// the fine control net of the face layout whose surface comes closest, in least squares, to a
// fitted head's vertices at their chart (u, w), with a bending term (second differences of the
// control net around the head and down it) that carries the shape over what the model does not
// cover: the openings, the ears' place, the crown around its pole. The crown's pole is held at
// the vertex landmark, its first row a ring in one plane through it (G1), and where the fitted
// head met the photos' outlines the net is pulled onto them too (the bending would draw the jaw
// and the skull in, off the silhouettes the fit reached). The chart and the knots are the same
// for every face, so the normal equations are factored once per fitter and a face costs three
// back-substitutions, and one per outline pull.
#pragma once
#include "face/head_fit.h"
#include "surface/spline_surface.h"
#include <Eigen/Sparse>
#include <string>
#include <vector>

namespace kao {

// A pull of the net's surface at (u, w) onto a plane, normal . S(u, w) = offset: a photo's outline
// met there by the fitted head (OutlineContact), so the net's smoothing does not draw it in.
struct NetPull {
    Vec2d uw{0.0};
    Vec3d normal{0.0};
    double offset = 0;
};

class HeadNetFitter {
public:
    // `chart[v]` is vertex v's (u, w) where `charted[v]`; `bending` weighs the smoothness term
    // against one vertex's squared distance. The layout's landmarks off the seams (`landmarks`)
    // are rows too, each weighing `landmark_weight` vertices: the net then comes close to the
    // feature points itself, smoothly, and S3.2's exact local solves are left with little.
    // Each pull of `fit` weighs `pull_weight` vertices.
    HeadNetFitter(const std::vector<Vec2d>& chart, const std::vector<char>& charted, double bending = kDefaultBending,
                  double landmark_weight = kDefaultLandmarkWeight, double pull_weight = kDefaultPullWeight);

    // The landmarks the fit takes targets for, in the order `fit` wants them.
    const std::vector<std::string>& landmarks() const { return landmark_names_; }
    // The net through `vertices` (indexed like the chart) and `landmark_targets` (one per
    // landmarks()), its pole at `pole`, pulled by `pulls` (rows added to the factored equations
    // through the Woodbury identity: one back-substitution per pull and a dense solve of their
    // count, the factor untouched).
    SplineSurface fit(const std::vector<Vec3d>& vertices, const Vec3d& pole, const std::vector<Vec3d>& landmark_targets,
                      const std::vector<NetPull>& pulls = {}) const;

    static constexpr double kDefaultBending = 5.0;
    static constexpr double kDefaultLandmarkWeight = 20.0;
    static constexpr double kDefaultPullWeight = 80.0;

private:
    // A point's row of basis weights on the unknowns, and the pole's share.
    struct Basis {
        std::vector<std::pair<int, double>> unknowns;
        double pole = 0;
    };
    Basis basis_at(const Vec2d& uw) const;
    // The pulls applied to the reduced unknowns `y` (see reduce_).
    void apply_pulls(const std::vector<NetPull>& pulls, const Vec3d& pole, Eigen::MatrixXd& y) const;
    // The net's unknowns (rows 1 on, unknowns x 3) of the reduced ones.
    Eigen::MatrixXd full(const Eigen::MatrixXd& y, const Vec3d& pole) const;

    struct Row {
        int vertex;  // a model vertex, or -1 - k for landmark k
        std::vector<std::pair<int, double>> unknowns;  // (unknown index, basis weight)
        double pole = 0;                                // the pole's share of the row
        double root_weight = 1;                         // the row's weight's square root
    };
    SplineSurface grid_;  // the fine knots (all control points at the origin)
    std::vector<Row> rows_;
    Eigen::SparseMatrix<double> bending_pole_;  // the bending term's column of the pole
    // The unknowns x (rows 1 on) from the reduced ones y = (a, b, rows 2 on): x = reduce_ y plus
    // the pole on row 1, whose points are pole + a cos + b sin (a G1 crown pole); the factor is
    // of reduce_^T N reduce_, and pole_column_ is what the pole adds to the normal equations'
    // right-hand side (N's row-1 columns summed, and the bending term's pole column).
    Eigen::SparseMatrix<double> reduce_;
    Eigen::VectorXd pole_column_;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
    int unknowns_ = 0;
    double pull_weight_ = kDefaultPullWeight;
    std::vector<std::string> landmark_names_;
};

// The net's pulls: one at each of the fit's outline contacts, at the contact vertex's chart (u, w).
std::vector<NetPull> outline_pulls(const HeadModel& model, const FittedHead& fit);

// The fitted head's net: each landmark's target is the feature point on its known axes and the
// fitted head on the rest, but the mouth's corners' the fitted head on every axis (their residuals
// are left to the smoothing levels); the pole is the vertex landmark "v" (the feature point when
// fully known); pulled onto the outline at the fit's outline contacts.
SplineSurface fitted_head_net(const HeadModel& model, const FittedHead& fit, const std::vector<FeaturePoint>& points);

// The net of one of the model's own shapes in the model's frame (cm), every landmark where the
// shape has it, no outline: what the expression library is encoded from (a shape posed by an
// expression against the same shape unposed, both through this one procedure).
SplineSurface model_shape_net(const HeadModel& model, const Eigen::VectorXd& shape);

}  // namespace kao
