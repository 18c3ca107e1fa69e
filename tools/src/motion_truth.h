// The measure of tools/bench --expression-truth (kao issue 13, "Against the model's own truth"):
// kao's motion of the skin under an expression against the head model's own motion, vertex by
// vertex over the face [S5.2]. Lengths are the model's (centimetres; kao's faces of the model's
// photographs are in the same units, the photos' calibration being the model's units per pixel).
#pragma once
#include "base/math.h"
#include "face/head_model.h"
#include <cstddef>
#include <vector>

namespace kao {

// "The face": the charted model vertices (the ears are never charted) whose chart (u, w) lies
// from the hairline (tr's w) to the chin's lowest point (me's w) and within 70 degrees of the
// front midline (u = 0.5; the tragion sits at 90). It is the region kao build's --reference-mesh
// figures measure (render/reference_figures), so the truth figures and the shape figures speak
// of the same skin: what a camera sees of a face, where expressions act; the scalp, the neck and
// the sides of the head behind the cheeks are left out, the model's expressions barely move them
// and their many vertices would only dilute the mean.
bool in_truth_face(const Vec2d& uw);
std::vector<int> truth_face_vertices(const HeadModel& m);

// Which margin of one of the model's openings each vertex belongs to, by the mesh's topology:
// the opening's boundary loop (face/head_openings: the lips' inner line, a lid margin) is split at
// its two corners (its vertices of least and greatest x) into the upper and the lower arc, and a
// vertex belongs to the arc fewer mesh edges away (the loop is a hole: no edge crosses it). Per
// vertex: 0 the upper margin, 1 the lower, -1 neither (as near both, or not connected).
// Why: the chart (kao-chart.json) projected the model's neutral head, mouth closed, onto kao's
// skin, so the lips' contact surfaces (the model's inner lips, pressed together) land on the
// nearest skin, often the other lip's side of the seam; a jawOpen then moves them with the wrong
// jaw by 3 to 4 cm.
std::vector<int> margin_sides(const HeadModel& m, const std::vector<int>& loop);

// The figures of one expression on one head.
struct MotionFigures {
    double largest = 0;     // the largest |d_model| over the face
    double mean_error = 0;  // mean |d_kao - d_model| over the face
    double mean_error_over_largest = 0;
    // The same mean over the vertices that really move (|d_model| > kMovingShare of the largest),
    // over the largest: the stricter figure (the face's still part does not dilute it).
    double moving_mean_error_over_largest = 0;
    // mean |d_model| over the largest: the error of a face that did not move at all, the
    // baseline the mean error has to beat.
    double still_mean_over_largest = 0;
    double still_moving_mean_over_largest = 0;  // the same over the moving vertices
    double largest_error = 0;    // the largest |d_kao - d_model|, at `largest_error_at` (an index
    size_t largest_error_at = 0; // into the motions): where kao errs most
    size_t vertices = 0, moving = 0;
};
constexpr double kMovingShare = 0.10;

// kao's and the model's displacement at the same vertices (equal sizes, not empty). Where the
// model does not move at all (largest 0), a ratio is 0 if kao does not either, else infinite.
MotionFigures compare_motion(const std::vector<Vec3d>& kao_motion, const std::vector<Vec3d>& model_motion);

}  // namespace kao
