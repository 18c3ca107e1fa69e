// The head model's openings: the boundary loops of its mesh at the eyes and the mouth (the lid
// margins and the lips' inner line; the model leaves the eyeballs and the mouth's inside out), found
// from the mesh's topology and named by the landmarks nearest them. face/head_interior places the
// eyeballs and the teeth from them.
#pragma once
#include "face/head_model.h"
#include <vector>

namespace kao {

// Every boundary loop of a triangle mesh (edges used by one triangle only), each in order around
// the loop, starting at its lowest vertex index; loops sorted by that index. Deterministic.
std::vector<std::vector<int>> boundary_loops(const std::vector<std::array<int, 3>>& triangles);

// The loops around the landmarks en/ex (each eye) and sto (the mouth) of the model's neutral
// head: for each, the loop whose centroid is nearest. Throws RenderError when the mesh has fewer
// than three loops or one loop would serve two openings.
HeadOpenings find_head_openings(const HeadModel& model);

}  // namespace kao
