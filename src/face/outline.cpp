// Outline snapping: which rows, which side of the silhouette, and pixel -> world.
#include "face/outline.h"
#include "face/face_layout.h"
#include <cmath>

namespace kao {

namespace {

// The silhouette edge at a (fractional) row, or NaN where there is none.
double edge(const PhotoSilhouette& s, double row, bool last) {
    const int r = int(std::lround(row - 0.5));
    if (r < 0 || r >= int(s.first.size()) || s.first[size_t(r)] < 0) return NAN;
    return last ? s.last[size_t(r)] : s.first[size_t(r)];
}

bool in_any(double w, std::initializer_list<std::pair<double, double>> ranges) {
    for (const auto& [a, b] : ranges)
        if (w >= a && w <= b) return true;
    return false;
}

}  // namespace

std::vector<OutlinePoint> outline_points(const SplineSurface& coarse, const PhotoMapping& m, ShownSide shows,
                                         const PhotoSilhouette& front, const PhotoSilhouette& side) {
    const FaceLayout& l = face_layout();
    const double ear_top = l.node.at("t_l").y - 0.06, jaw = l.node.at("go_l").y;
    std::vector<OutlinePoint> out;
    for (double w : l.fine_w) {
        // Front photo: the head's sides, above the ears and along the jaw (the ears and the
        // shoulders are not the head's outline).
        if (in_any(w, {{0.10, ear_top}, {jaw - 0.07, jaw + 0.02}})) {
            for (double u : {0.75, 0.25}) {
                const Vec3d c = coarse.evaluate(u, w);
                const double row = m.front_cy - c.y / m.front_scale;
                const double x = edge(front, row, u > 0.5);  // the subject's left is the image's right
                if (std::isnan(x)) continue;
                out.push_back({Vec2d(u, w), Vec3d((x + (u > 0.5 ? 1.0 : 0.0) - m.front_cx) * m.front_scale, c.y, c.z), kKnownX});
            }
        }
        // Side photo: the back of the head and neck, and the forehead and chin of the profile.
        const bool back = in_any(w, {{0.03, 0.90}}), fore = in_any(w, {{0.03, 0.25}, {0.66, 0.72}});
        for (double u : {0.0, 0.5}) {
            if ((u == 0.0 && !back) || (u == 0.5 && !fore)) continue;
            const Vec3d c = coarse.evaluate(u, w);
            const double row = m.a * (m.front_cy - c.y / m.front_scale) + m.b;
            // With the right side shown the face looks to the image's right: the front is the
            // silhouette's last pixel, the back its first; the other way round for the left.
            const bool want_last = (u == 0.5) == (shows == ShownSide::Right);
            const double z = edge(side, row, want_last);
            if (std::isnan(z)) continue;
            const double px = z + (want_last ? 1.0 : 0.0);
            out.push_back({Vec2d(u, w), Vec3d(c.x, c.y, m.side_sign * (px - m.side_cz) * m.side_scale), kKnownZ});
        }
    }
    return out;
}

}  // namespace kao
