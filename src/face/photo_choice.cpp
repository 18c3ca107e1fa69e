// Photo choice [S4.8]: per skin patch from its mean normal and the face file's regions, blended
// across a band of patches at the seams between choices.
#include "face/photo_choice.h"
#include "face/photo_regions.h"
#include <algorithm>
#include <cmath>
#include <functional>

namespace kao {

SkinGrid photographed_skin(const FaceSurface& face) {
    SkinGrid g;
    g.patches = face.skin_patches(true);
    g.u_breaks = face.fine_photographed.u().breaks();
    g.w_breaks = face.fine_photographed.w().breaks();
    return g;
}

Vec3d mean_normal(const BiquarticPatch& p) {
    constexpr int kSamples = 5;
    Vec3d sum(0.0);
    for (int j = 0; j < kSamples; ++j)
        for (int i = 0; i < kSamples; ++i) {
            const PatchSample s = p.sample((i + 0.5) / kSamples, (j + 0.5) / kSamples);
            sum += s.pu.cross(s.pw);  // |Pu x Pw|: the area element, so large parts count more
        }
    return sum.length() > 0 ? sum.normalized() : Vec3d(0, 0, 1);
}

double front_weight_by_normal(const Vec3d& n) {
    const double across = std::abs(n.x), horizontal = std::hypot(n.x, n.z);
    if (horizontal < kUpOrDown * std::max(n.length(), 1e-300)) return 0.0;
    const double deg = degrees(std::atan2(across, n.z));  // 0 the front, 90 a side, 180 the back
    return std::clamp((kSideBeyondDeg - deg) / (kSideBeyondDeg - kFrontWithinDeg), 0.0, 1.0);
}

PhotoSource source_by_normal(const Vec3d& n) {
    const double f = front_weight_by_normal(n);
    return f >= 1.0 ? PhotoSource::Front : f <= 0.0 ? PhotoSource::Side : PhotoSource::Blend;
}

namespace {

double weight_of(PhotoSource s) { return s == PhotoSource::Front ? 1.0 : s == PhotoSource::Side ? 0.0 : 0.5; }

// +1 if Pu x Pw points out of the head on this grid, else -1: the sign that agrees with the
// direction from the skin's centroid to each patch, summed over all patches.
double outward_sign(const std::vector<BiquarticPatch>& patches, const std::vector<Vec3d>& normals) {
    Vec3d centroid(0.0);
    for (const BiquarticPatch& p : patches) centroid += p.evaluate(0.5, 0.5);
    centroid /= double(std::max<size_t>(1, patches.size()));
    double agreement = 0;
    for (size_t k = 0; k < patches.size(); ++k) agreement += normals[k].dot(patches[k].evaluate(0.5, 0.5) - centroid);
    return agreement >= 0 ? 1.0 : -1.0;
}

// The four grid neighbours of a patch (u wraps round the head; w stops at the pole and the neck).
template <class Visit>
void for_each_neighbour(int ku, int kw, int su, int sw, const Visit& visit) {
    visit((ku + 1) % su, kw);
    visit((ku + su - 1) % su, kw);
    if (kw > 0) visit(ku, kw - 1);
    if (kw + 1 < sw) visit(ku, kw + 1);
}

// A McShane-Whitney envelope of the targets with slope `step` per patch: the largest function at
// most the targets (`below`), or the smallest at least them, that is within `step` of each
// neighbour. Relaxed sweep by sweep (values travel at most 1 / step patches, so few sweeps).
std::vector<double> envelope(const std::vector<double>& target, int su, int sw, double step, bool below) {
    std::vector<double> e = target;
    for (bool changed = true; changed;) {
        changed = false;
        for (int kw = 0; kw < sw; ++kw)
            for (int ku = 0; ku < su; ++ku) {
                double& v = e[size_t(ku) + size_t(su) * size_t(kw)];
                for_each_neighbour(ku, kw, su, sw, [&](int nu, int nw) {
                    const double from = e[size_t(nu) + size_t(su) * size_t(nw)] + (below ? step : -step);
                    if (below ? from < v - 1e-12 : from > v + 1e-12) v = from, changed = true;
                });
            }
    }
    return e;
}

// Each corner's weight: the mean of the patches that meet there (at the crown's pole, every patch
// of the first row).
std::vector<double> corner_weights(const std::vector<double>& weight, int su, int sw) {
    std::vector<double> corner(size_t(su) * size_t(sw + 1), 0.0);
    for (int j = 0; j <= sw; ++j)
        for (int i = 0; i < su; ++i) {
            double sum = 0;
            int n = 0;
            auto add = [&](int ku, int kw) {
                if (kw < 0 || kw >= sw) return;
                sum += weight[size_t(ku) + size_t(su) * size_t(kw)];
                ++n;
            };
            if (j == 0) {
                for (int ku = 0; ku < su; ++ku) add(ku, 0);
            } else {
                for (int ku : {(i + su - 1) % su, i}) add(ku, j - 1), add(ku, j);
            }
            corner[size_t(i) + size_t(su) * size_t(j)] = sum / n;
        }
    return corner;
}

}  // namespace

PhotoChoice PhotoChoice::everywhere(PhotoSource source) {
    PhotoChoice c;
    c.outside_ = weight_of(source);
    return c;
}

double PhotoChoice::front_weight(size_t patch, double u, double w) const {
    if (patch >= source_.size()) return outside_;
    const int su = spans_u_, ku = int(patch % size_t(su)), kw = int(patch / size_t(su));
    auto at = [&](int i, int j) { return corner_[size_t(i % su) + size_t(su) * size_t(j)]; };
    u = std::clamp(u, 0.0, 1.0), w = std::clamp(w, 0.0, 1.0);
    return (1 - w) * ((1 - u) * at(ku, kw) + u * at(ku + 1, kw)) + w * ((1 - u) * at(ku, kw + 1) + u * at(ku + 1, kw + 1));
}

PhotoChoice choose_photos(const SkinGrid& grid, const TextureParameters& params) {
    PhotoChoice c;
    const int su = c.spans_u_ = grid.spans_u(), sw = c.spans_w_ = grid.spans_w();
    const size_t n = size_t(su) * size_t(sw);
    std::vector<Vec3d> normals(n);
    for (size_t k = 0; k < n; ++k) normals[k] = mean_normal(grid.patches[k]);
    const double sign = outward_sign(grid.patches, normals);
    c.source_.resize(n);
    c.target_.resize(n);
    for (size_t k = 0; k < n; ++k) {
        const double u = 0.5 * (grid.u_breaks[k % size_t(su)] + grid.u_breaks[k % size_t(su) + 1]);
        const double w = 0.5 * (grid.w_breaks[k / size_t(su)] + grid.w_breaks[k / size_t(su) + 1]);
        const Vec3d out = normals[k] * sign;
        auto choose = [&](std::optional<PhotoSource> s) {
            c.source_[k] = s ? *s : source_by_normal(out);
            c.target_[k] = s ? weight_of(*s) : front_weight_by_normal(out);
        };
        if (params.blend == PhotoBlend::Front) choose(PhotoSource::Front);
        else if (params.blend == PhotoBlend::Side) choose(PhotoSource::Side);
        else choose(neck_region().contains(u, w) ? std::optional(PhotoSource::Side) : std::nullopt);
        for (const PhotoRegion& r : params.regions)
            if (r.contains(u, w)) choose(r.photo);
    }
    const double step = 1.0 / std::max(1, params.band_patches);
    const std::vector<double> below = envelope(c.target_, su, sw, step, true);
    const std::vector<double> above = envelope(c.target_, su, sw, step, false);
    c.weight_.resize(n);
    for (size_t k = 0; k < n; ++k) c.weight_[k] = 0.5 * (below[k] + above[k]);
    c.corner_ = corner_weights(c.weight_, su, sw);
    return c;
}

}  // namespace kao
