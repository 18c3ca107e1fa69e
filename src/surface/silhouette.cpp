// Silhouette: marching squares on dot(normal, view) over each patch's sample grid.
#include "surface/silhouette.h"

namespace kao {

namespace {

// The zero of f along one cell edge, if its ends differ in sign.
bool crossing(const Vec3d& pa, double fa, const Vec3d& pb, double fb, Vec3d& out) {
    if ((fa > 0) == (fb > 0)) return false;
    const double t = fa / (fa - fb);
    out = pa + (pb - pa) * t;
    return true;
}

// One cell's segments. Corners counter-clockwise: (i,j), (i+1,j), (i+1,j+1), (i,j+1); f at the
// cell's centre is asked for only in the rare saddle case.
template <class CentreValue>
void cell_segments(const Vec3d p[4], const double f[4], const CentreValue& centre_value, std::vector<SilhouetteSegment>& out) {
    Vec3d x[4];
    int n = 0;
    for (int e = 0; e < 4; ++e)
        if (crossing(p[e], f[e], p[(e + 1) % 4], f[(e + 1) % 4], x[n])) ++n;
    if (n == 2) out.push_back({x[0], x[1]});
    if (n != 4) return;
    // A saddle: corners 0 and 2 share a sign. If the centre shares it too, they are joined
    // through the middle and the crossings pair around corners 1 and 3; else around 0 and 2.
    if ((centre_value() > 0) == (f[0] > 0)) {
        out.push_back({x[0], x[1]});
        out.push_back({x[2], x[3]});
    } else {
        out.push_back({x[3], x[0]});
        out.push_back({x[1], x[2]});
    }
}

}  // namespace

std::vector<SilhouetteSegment> silhouette_segments(const std::vector<BiquarticPatch>& patches, const Vec3d& view,
                                                   int samples_per_patch) {
    return std::move(silhouette_segments(patches, std::vector<Vec3d>{view}, samples_per_patch).front());
}

std::vector<std::vector<SilhouetteSegment>> silhouette_segments(const std::vector<BiquarticPatch>& patches,
                                                                const std::vector<Vec3d>& views, int samples_per_patch) {
    const int n = samples_per_patch + 1;
    std::vector<double> t(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) t[size_t(k)] = double(k) / samples_per_patch;
    std::vector<Vec3d> points(size_t(n) * size_t(n)), normals(points.size());
    std::vector<std::vector<SilhouetteSegment>> out(views.size());
    for (const BiquarticPatch& patch : patches) {
        patch.evaluate_grid(t.data(), n, t.data(), n, points.data(), normals.data());
        for (size_t v = 0; v < views.size(); ++v)
            for (int j = 0; j + 1 < n; ++j)
                for (int i = 0; i + 1 < n; ++i) {
                    const size_t c[4] = {size_t(i + n * j), size_t(i + 1 + n * j), size_t(i + 1 + n * (j + 1)), size_t(i + n * (j + 1))};
                    Vec3d p[4];
                    double f[4];
                    for (int k = 0; k < 4; ++k) {
                        p[k] = points[c[k]];
                        f[k] = normals[c[k]].dot(views[v]);
                    }
                    auto centre = [&] {
                        return patch.normal(t[size_t(i)] + 0.5 / samples_per_patch, t[size_t(j)] + 0.5 / samples_per_patch).dot(views[v]);
                    };
                    cell_segments(p, f, centre, out[v]);
                }
    }
    return out;
}

}  // namespace kao
