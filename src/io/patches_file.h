// The --patches-out file of `kao build`: the built patch network as other tools read it (JSON,
// "kao_patches": 1). Per patch: its 25 control points (index i + 5*j, i along u), its part
// (skin, cavity, teeth) and its four edges in the order w=0, u=1, w=1, u=0, each with its join:
// "C2" (shared), "G1" (an opening's corner [S3.4]), "open" (a seam or the network's edge) or
// "pole" (collapsed to a point); a shared edge names its neighbour patch and edge and whether
// the neighbour runs the other way.
#pragma once
#include "face/face_surface.h"
#include "surface/patch_network.h"
#include <nlohmann/json.hpp>
#include <vector>

namespace kao {

// `parts`: per patch of `net`; `g1_edges`: the borders joined G1 (face/opening_corners'
// g1_corner_edges), every other shared border is C2.
nlohmann::json patches_json(const PatchNetwork& net, const std::vector<FacePart>& parts,
                            const std::vector<EdgeRef>& g1_edges);

}  // namespace kao
