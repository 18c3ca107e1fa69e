// Re-evaluating a diced mesh's vertices on another time's patch network: the inner grids a row
// at a time (BiquarticPatch::evaluate_grid, at the dicing's own parameters), the shared corner
// and border vertices one by one.
#include "tessellate/mesh_vertices.h"
#include <tbb/parallel_for.h>
#include <stdexcept>
#include <string>

namespace kao {

namespace {

void evaluate_inner_grid(const TriangleMesh::InnerGrid& g, const std::vector<BiquarticPatch>& patches, MeshVertices& out) {
    std::vector<double> us(size_t(g.nu - 1)), ws(size_t(g.nw - 1));
    for (int i = 1; i < g.nu; ++i) us[size_t(i - 1)] = double(i) / g.nu;
    for (int j = 1; j < g.nw; ++j) ws[size_t(j - 1)] = double(j) / g.nw;
    std::vector<Vec3d> points(us.size() * ws.size()), normals(points.size());
    patches[g.patch].evaluate_grid(us.data(), g.nu - 1, ws.data(), g.nw - 1, points.data(), normals.data());
    for (size_t k = 0; k < points.size(); ++k) {
        out.positions[g.first_vertex + k] = to_float(points[k]);
        out.normals[g.first_vertex + k] = to_float(normals[k]);
    }
}

}  // namespace

MeshVertices vertices_on(const TriangleMesh& mesh, const PatchNetwork& network) {
    return vertices_on(mesh, network.patches());
}

MeshVertices vertices_on(const TriangleMesh& mesh, const std::vector<BiquarticPatch>& patches) {
    const size_t n = mesh.vertex_patch.size();
    for (uint32_t p : mesh.vertex_patch)
        if (p >= patches.size())
            throw std::invalid_argument("vertices_on: a vertex of patch " + std::to_string(p) + " on a network of " +
                                        std::to_string(patches.size()) + " patches");
    MeshVertices out;
    out.positions.resize(n);
    out.normals.resize(n);
    std::vector<uint8_t> in_grid(n, 0);
    for (const TriangleMesh::InnerGrid& g : mesh.inner_grids)
        std::fill_n(in_grid.begin() + g.first_vertex, size_t(g.nu - 1) * size_t(g.nw - 1), uint8_t(1));
    tbb::parallel_for(size_t(0), mesh.inner_grids.size(),
                      [&](size_t k) { evaluate_inner_grid(mesh.inner_grids[k], patches, out); });
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 1024), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t i = r.begin(); i < r.end(); ++i) {
            if (in_grid[i]) continue;
            const BiquarticPatch& patch = patches[mesh.vertex_patch[i]];
            const double u = mesh.vertex_uw[i].x, w = mesh.vertex_uw[i].y;
            out.positions[i] = to_float(patch.evaluate(u, w));
            out.normals[i] = to_float(patch.normal(u, w));
        }
    });
    return out;
}

}  // namespace kao
