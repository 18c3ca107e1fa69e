// PatchNetwork: bi-quartic patches plus the topology of their shared borders. Tessellation uses
// it to give both sides of a shared border the same vertices (no cracks); the face model's
// continuity work [S3.4] uses it to find which patches meet where.
#pragma once
#include "surface/biquartic_patch.h"
#include <cstdint>
#include <vector>

namespace kao {

// One side of a border: patch index and which of its edges.
struct EdgeRef {
    uint32_t patch = 0;
    PatchEdge edge = PatchEdge::W0;
};

// A border of the network: one or two patch edges over the same curve. `sides[0]` owns it: its
// parameter direction is the border's. `reversed` says the second side runs the other way.
struct Border {
    EdgeRef sides[2];
    bool shared = false;
    bool reversed = false;
    bool collapsed = false;  // the curve is a single point (a pole): one vertex, never shared
};

class PatchNetwork {
public:
    PatchNetwork() = default;
    // Finds shared borders: two patch edges whose five control points coincide (either direction)
    // within `tolerance` (relative to the network's size) are joined. An edge whose five points
    // coincide is collapsed (a pole, like the crown of a head): its two corners are one vertex.
    explicit PatchNetwork(std::vector<BiquarticPatch> patches, double tolerance = 1e-9);

    const std::vector<BiquarticPatch>& patches() const { return patches_; }
    const BiquarticPatch& patch(uint32_t i) const { return patches_[i]; }
    size_t size() const { return patches_.size(); }

    const std::vector<Border>& borders() const { return borders_; }
    // The border index of a patch edge.
    uint32_t border_of(uint32_t patch, PatchEdge e) const { return edge_border_[4 * patch + int(e)]; }
    // Corner vertices shared by patches: corner k of a patch (0: (0,0), 1: (1,0), 2: (1,1), 3: (0,1)).
    uint32_t corner_of(uint32_t patch, int k) const { return corner_id_[4 * patch + k]; }
    uint32_t corner_count() const { return corner_count_; }
    // The patch and corner index that defines a shared corner's position.
    std::pair<uint32_t, int> corner_owner(uint32_t corner) const { return corner_owner_[corner]; }

private:
    void find_borders(double tolerance);
    void find_corners();

    std::vector<BiquarticPatch> patches_;
    std::vector<Border> borders_;
    std::vector<uint32_t> edge_border_;
    std::vector<uint32_t> corner_id_;
    std::vector<std::pair<uint32_t, int>> corner_owner_;
    uint32_t corner_count_ = 0;
};

// Whether two networks have the same topology: as many patches, and the same patch edges joined
// (shared, the same way round, or collapsed), whichever side owns each border. The same surface
// at another time keeps it unless a moving part comes to touch another or leaves it.
bool same_topology(const PatchNetwork& a, const PatchNetwork& b);

// The corners (0..3, see PatchNetwork::corner_of) at the start and end of a patch edge.
std::pair<int, int> edge_corners(PatchEdge e);
// (u, w) on a patch of parameter t along one of its edges.
Vec2d edge_parameter(PatchEdge e, double t);

}  // namespace kao
