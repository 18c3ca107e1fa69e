// The photos' outlines as the head-model fit reads them [S4.2; docs/ARCHITECTURE.md: global shape, step 1]: sampled rows of
// each photo's silhouette turned into world terms: at height y, the head's extreme coordinate on
// one axis (the front photo: its two sides in X; the side photo: the profile's front and back in
// Z, the back carrying the skull, the nape and the neck that no feature point does), with the
// edge's outward normal in the photo's plane, so a fit measures its miss across the edge (as the
// report's outline figures do) and not along the row, where the crown and the jaw run nearly flat.
#pragma once
#include "face/outline.h"
#include "face/photo_reconstruction.h"
#include <vector>

namespace kao {

struct OutlineSample {
    double y = 0;       // world height
    int axis = 0;       // 0: X (front photo), 2: Z (side photo)
    int direction = 1;  // +1: the largest coordinate there, -1: the smallest
    double value = 0;   // the silhouette's edge, world units
    // The edge's outward unit normal in the photo's plane: (along `axis`, along Y), from the
    // neighbouring rows of the same edge.
    double normal_axis = 0, normal_y = 0;
};

// Rows every `spacing` world units from the top of each silhouette down, each edge's normal from
// its neighbours within 1.5 spacings (an edge row with none takes the horizontal one).
std::vector<OutlineSample> outline_samples(const PhotoSilhouette& front, const PhotoSilhouette& side,
                                           const PhotoMapping& mapping, double spacing);

}  // namespace kao
