// The --patches-out file: a patch network's nets, neighbours and joins as JSON.
#include "io/patches_file.h"

namespace kao {

namespace {

nlohmann::json vec(const Vec3d& v) { return {v.x, v.y, v.z}; }

// Edge `e` of patch `p`: its join, and across a shared border the neighbour's side.
nlohmann::json edge_json(const PatchNetwork& net, uint32_t p, int e, const std::vector<char>& g1) {
    const uint32_t bi = net.border_of(p, PatchEdge(e));
    const Border& b = net.borders()[bi];
    nlohmann::json edge = {{"join", b.collapsed ? "pole" : !b.shared ? "open" : g1[bi] ? "G1" : "C2"}};
    if (b.shared) {
        const EdgeRef& other = b.sides[0].patch == p && int(b.sides[0].edge) == e ? b.sides[1] : b.sides[0];
        edge["neighbour"] = other.patch;
        edge["neighbour_edge"] = int(other.edge);
        edge["reversed"] = b.reversed;
    }
    return edge;
}

}  // namespace

nlohmann::json patches_json(const PatchNetwork& net, const std::vector<FacePart>& parts,
                            const std::vector<EdgeRef>& g1_edges) {
    std::vector<char> g1(net.borders().size(), 0);
    for (const EdgeRef& e : g1_edges) g1[net.border_of(e.patch, e.edge)] = 1;
    nlohmann::json patches = nlohmann::json::array();
    for (uint32_t p = 0; p < net.size(); ++p) {
        nlohmann::json cps = nlohmann::json::array();
        for (const Vec3d& c : net.patch(p).net()) cps.push_back(vec(c));
        nlohmann::json edges = nlohmann::json::array();
        for (int e = 0; e < 4; ++e) edges.push_back(edge_json(net, p, e, g1));
        patches.push_back({{"control_points", cps}, {"edges", edges}, {"part", face_part_name(parts[p])}});
    }
    return {{"kao_patches", 1},
            {"control_point_index", "i + 5*j, i along u"},
            {"edge_order", {"w=0", "u=1", "w=1", "u=0"}},
            {"patches", patches}};
}

}  // namespace kao
