// A coarse depth buffer of the network's 8 x 8 grids: each cell keeps the farthest the nearest
// surface over it can be; a patch is seen where its nearest possible depth is in front of that.
#include "tessellate/patch_visibility.h"
#include "tessellate/flatness.h"
#include <tbb/parallel_for.h>
#include <algorithm>
#include <cmath>
#include <limits>

namespace kao {

namespace {

constexpr int kGrid = 8;            // segments per direction of a patch's coarse grid
constexpr int kPoints = kGrid + 1;  // grid points per direction
constexpr double kCellPx = 2.0;     // frame pixels per buffer cell, each way

// A patch's coarse grid on the buffer: points in cell units with their depths, and how far the
// grid may stray from the patch (world units, the flatness bound at kGrid segments).
struct ProjectedGrid {
    double x[kPoints * kPoints], y[kPoints * kPoints], depth[kPoints * kPoints];
    double stray = 0;
    int in_front = 0;  // points in front of the near plane
    bool behind() const { return in_front == 0; }
};

struct DepthBuffer {
    int width = 0, height = 0;
    double x0 = 0, y0 = 0;  // raster position of the buffer's upper-left corner
    std::vector<double> far;  // per cell: the farthest the nearest surface can be (inf: none)
};

ProjectedGrid project_grid(const BiquarticPatch& patch, const DicingCamera& cam, const DepthBuffer& buffer) {
    double t[kPoints];
    for (int k = 0; k < kPoints; ++k) t[k] = double(k) / kGrid;
    Vec3d p[kPoints * kPoints], n[kPoints * kPoints];
    patch.evaluate_grid(t, kPoints, t, kPoints, p, n);
    ProjectedGrid g;
    const PatchBend b = patch_bend(patch);
    g.stray = (b.uu + 2.0 * b.uw + b.ww) / (8.0 * kGrid * kGrid);
    for (int k = 0; k < kPoints * kPoints; ++k) {
        Vec2d r;
        if (!cam.project(p[k], r, g.depth[k])) continue;
        ++g.in_front;
        g.x[k] = (r.x - buffer.x0) / kCellPx;
        g.y[k] = (r.y - buffer.y0) / kCellPx;
    }
    return g;
}

// Calls f(cell index, depth) for every buffer cell whose centre lies in the triangle (a, b, c) of
// the grid, with the depth interpolated as 1/depth is (linear on screen), and with `corners` for
// the cells of its three corners too (a seen triangle smaller than a cell is not lost; an
// occluder must not fill a cell it only touches).
template <class F>
void rasterise(const ProjectedGrid& g, int a, int b, int c, const DepthBuffer& buf, bool corners, const F& f) {
    const int v[3] = {a, b, c};
    for (int k : v) {
        const int cx = int(std::floor(g.x[k])), cy = int(std::floor(g.y[k]));
        if (corners && cx >= 0 && cy >= 0 && cx < buf.width && cy < buf.height)
            f(size_t(cy) * buf.width + cx, g.depth[k]);
    }
    const double ax = g.x[a], ay = g.y[a], bx = g.x[b], by = g.y[b], cx = g.x[c], cy = g.y[c];
    const double area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    if (std::abs(area) < 1e-12) return;
    const int x_lo = std::max(0, int(std::ceil(std::min({ax, bx, cx}) - 0.5)));
    const int x_hi = std::min(buf.width - 1, int(std::floor(std::max({ax, bx, cx}) - 0.5)));
    const int y_lo = std::max(0, int(std::ceil(std::min({ay, by, cy}) - 0.5)));
    const int y_hi = std::min(buf.height - 1, int(std::floor(std::max({ay, by, cy}) - 0.5)));
    const double inv_a = 1.0 / g.depth[a], inv_b = 1.0 / g.depth[b], inv_c = 1.0 / g.depth[c];
    for (int y = y_lo; y <= y_hi; ++y)
        for (int x = x_lo; x <= x_hi; ++x) {
            const double px = x + 0.5, py = y + 0.5;
            const double wa = ((bx - px) * (cy - py) - (by - py) * (cx - px)) / area;
            const double wb = ((cx - px) * (ay - py) - (cy - py) * (ax - px)) / area;
            const double wc = 1.0 - wa - wb;
            if (wa < 0 || wb < 0 || wc < 0) continue;
            f(size_t(y) * buf.width + x, 1.0 / (wa * inv_a + wb * inv_b + wc * inv_c));
        }
}

// Every triangle of the grid (two per cell).
template <class F>
void rasterise_grid(const ProjectedGrid& g, const DepthBuffer& buf, bool corners, const F& f) {
    for (int j = 0; j < kGrid; ++j)
        for (int i = 0; i < kGrid; ++i) {
            const int a = i + kPoints * j, b = a + 1, c = a + 1 + kPoints, d = a + kPoints;
            rasterise(g, a, b, c, buf, corners, f);
            rasterise(g, a, c, d, buf, corners, f);
        }
}

// Each cell's value replaced by the largest over it and its eight neighbours: an occluder's
// outline may be off by up to a cell.
std::vector<double> widened(const DepthBuffer& buf) {
    std::vector<double> out(buf.far.size());
    for (int y = 0; y < buf.height; ++y)
        for (int x = 0; x < buf.width; ++x) {
            double v = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    v = nx < 0 || ny < 0 || nx >= buf.width || ny >= buf.height
                            ? std::numeric_limits<double>::infinity()
                            : std::max(v, buf.far[size_t(ny) * buf.width + nx]);
                }
            out[size_t(y) * buf.width + x] = v;
        }
    return out;
}

}  // namespace

std::vector<uint8_t> hidden_patches(const PatchNetwork& net, const DicingCamera& cam) {
    DepthBuffer buf;
    const double margin = 0.05 * std::max(cam.width, cam.height);
    buf.x0 = buf.y0 = -margin;
    buf.width = int(std::ceil((cam.width + 2 * margin) / kCellPx));
    buf.height = int(std::ceil((cam.height + 2 * margin) / kCellPx));
    buf.far.assign(size_t(buf.width) * buf.height, std::numeric_limits<double>::infinity());

    std::vector<ProjectedGrid> grids(net.size());
    tbb::parallel_for(size_t(0), net.size(), [&](size_t p) { grids[p] = project_grid(net.patch(uint32_t(p)), cam, buf); });
    // The occluders, in patch order (a minimum: the same buffer whatever the order).
    for (const ProjectedGrid& g : grids) {
        if (g.in_front < kPoints * kPoints) continue;
        rasterise_grid(g, buf, false,
                       [&](size_t cell, double depth) { buf.far[cell] = std::min(buf.far[cell], depth + g.stray); });
    }
    const std::vector<double> far = widened(buf);
    std::vector<uint8_t> hidden(net.size(), 0);
    tbb::parallel_for(size_t(0), net.size(), [&](size_t p) {
        const ProjectedGrid& g = grids[p];
        if (g.in_front < kPoints * kPoints) {
            hidden[p] = g.behind();
            return;
        }
        bool seen = false;
        rasterise_grid(g, buf, true,
                       [&](size_t cell, double depth) { seen = seen || depth - g.stray <= far[cell] * (1 + 1e-6); });
        hidden[p] = !seen;
    });
    return hidden;
}

}  // namespace kao
