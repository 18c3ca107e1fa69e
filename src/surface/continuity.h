// Continuity across the shared borders of a patch network [S3.4]: the largest position gap, the
// largest angle between tangent planes, and the largest relative jump of the curvature vector of
// the cross-border curves (which C2 keeps continuous), sampled along every shared border; the
// borders meant to be G1 (tangent planes continuous, curvature free) are measured apart, by the
// angle between their tangent planes only.
#pragma once
#include "surface/patch_network.h"

namespace kao {

struct ContinuityMeasure {
    int shared_borders = 0;        // the C2 ones: shared and not G1
    int g1_borders = 0;            // shared borders among the G1 ones asked for
    double max_g1_tangent_gap = 0; // radians between the normals, across the G1 borders
    double max_position_gap = 0;   // world units
    double max_tangent_gap = 0;    // radians between the normals
    double max_curvature_gap = 0;  // |k_a - k_b| / max(|k_a|, |k_b|, 1 / length_scale)
};

// `length_scale` (e.g. the face width) keeps the relative curvature jump meaningful where the
// surface is nearly flat. `g1_edges` names the G1 borders by one of their patch edges.
ContinuityMeasure measure_continuity(const PatchNetwork& network, double length_scale,
                                     const std::vector<EdgeRef>& g1_edges = {}, int samples_per_border = 9);

}  // namespace kao
