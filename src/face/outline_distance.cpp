// Outline distance: photo rows to world heights, per-row crossings, point-to-segment distances.
#include "face/outline_distance.h"
#include <algorithm>
#include <cmath>
#include <limits>

namespace kao {

namespace {

// Photo row r's centre height (world y); the side photo's rows through S4.3's y' = a y + b.
double row_height(const PhotoMapping& m, PhotoPlane plane, int r) {
    const double row = r + 0.5, front_row = plane == PhotoPlane::Front ? row : (row - m.b) / m.a;
    return (m.front_cy - front_row) * m.front_scale;
}

// A horizontal pixel edge in the plane's horizontal axis (world x or z).
double pixel_to_plane(const PhotoMapping& m, PhotoPlane plane, double px) {
    return plane == PhotoPlane::Front ? (px - m.front_cx) * m.front_scale : m.side_sign * (px - m.side_cz) * m.side_scale;
}

Vec2d in_plane(const Vec3d& p, PhotoPlane plane) { return plane == PhotoPlane::Front ? Vec2d(p.x, p.y) : Vec2d(p.z, p.y); }

double segment_distance(const Vec2d& p, const OutlineSegment2& s) {
    const Vec2d d = s.b - s.a;
    const double len2 = d.dot(d);
    const double t = len2 > 0 ? std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0) : 0.0;
    return (s.a + d * t - p).length();
}

}  // namespace

std::vector<Vec2d> silhouette_boundary(const PhotoSilhouette& photo, const PhotoMapping& m, PhotoPlane plane,
                                       const std::vector<HeightBand>& bands) {
    std::vector<Vec2d> out;
    for (int r = 0; r < int(photo.first.size()); ++r) {
        const double y = row_height(m, plane, r);
        const bool in_band = std::any_of(bands.begin(), bands.end(), [&](const HeightBand& b) { return y >= b.lo && y <= b.hi; });
        if (!in_band || photo.first[size_t(r)] < 0) continue;
        out.emplace_back(pixel_to_plane(m, plane, photo.first[size_t(r)]), y);
        out.emplace_back(pixel_to_plane(m, plane, photo.last[size_t(r)] + 1.0), y);
    }
    return out;
}

std::vector<OutlineSegment2> outer_outline(const std::vector<SilhouetteSegment>& outline, PhotoPlane plane,
                                           const std::vector<double>& heights) {
    std::vector<Vec2d> low, high;  // per height with crossings: the outermost ones
    for (double y : heights) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const SilhouetteSegment& seg : outline) {
            const Vec2d a = in_plane(seg.a, plane), b = in_plane(seg.b, plane);
            if ((a.y - y) * (b.y - y) > 0 || a.y == b.y) continue;
            const double h = a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y);
            lo = std::min(lo, h);
            hi = std::max(hi, h);
        }
        if (lo > hi) continue;
        low.emplace_back(lo, y);
        high.emplace_back(hi, y);
    }
    std::vector<OutlineSegment2> out;
    for (const std::vector<Vec2d>* chain : {&low, &high})
        for (size_t k = 0; k + 1 < chain->size(); ++k) out.push_back({(*chain)[k], (*chain)[k + 1]});
    if (!low.empty()) {
        const size_t top = low.front().y > low.back().y ? 0 : low.size() - 1;
        out.push_back({low[top], high[top]});
    }
    return out;
}

std::vector<double> distances_to_outline(const std::vector<Vec2d>& points, const std::vector<OutlineSegment2>& outline) {
    std::vector<double> out;
    out.reserve(points.size());
    for (const Vec2d& p : points) {
        double best = std::numeric_limits<double>::infinity();
        for (const OutlineSegment2& s : outline) best = std::min(best, segment_distance(p, s));
        out.push_back(best);
    }
    return out;
}

OutlineFit outline_fit(const FaceSurface& s, const PhotoMapping& m, PhotoPlane plane, const PhotoSilhouette& photo) {
    const double width = s.face_width > 0 ? s.face_width : 1.0;
    const double top = s.fit("v")->target.y, bottom = s.fit("me")->target.y;
    const double tragion = 0.5 * (s.fit("t_l")->target.y + s.fit("t_r")->target.y);
    const std::vector<HeightBand> bands =
        plane == PhotoPlane::Front
            ? std::vector<HeightBand>{{bottom, tragion - 0.30 * width}, {tragion + 0.25 * width, top}}
            : std::vector<HeightBand>{{bottom, top}};
    // The surface's outline over every photo row of the head's height and a quarter face width
    // beyond it, so a surface taller or shorter than the photo is measured to its own outline.
    std::vector<double> heights;
    for (int r = 0; r < int(photo.first.size()); ++r) {
        const double y = row_height(m, plane, r);
        if (y >= bottom - 0.25 * width && y <= top + 0.25 * width) heights.push_back(y);
    }
    FacePatches p = s.patches();
    p.reference.resize(s.skin_patch_count());
    const Vec3d view = plane == PhotoPlane::Front ? Vec3d(0, 0, 1) : Vec3d(1, 0, 0);
    const std::vector<OutlineSegment2> outline = outer_outline(silhouette_segments(p.reference, view), plane, heights);
    std::vector<double> d = distances_to_outline(silhouette_boundary(photo, m, plane, bands), outline);
    OutlineFit f;
    f.samples = d.size();
    if (d.empty()) return f;
    std::sort(d.begin(), d.end());
    f.p95 = d[std::min(d.size() - 1, size_t(0.95 * double(d.size())))] / width;
    return f;
}

}  // namespace kao
