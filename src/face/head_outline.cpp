// Outline samples: photo rows to world heights and edges.
#include "face/head_outline.h"
#include <algorithm>
#include <cmath>

namespace kao {

namespace {

// Each edge's outward normal: the perpendicular of the chord between its neighbouring rows on the
// same edge (same axis and direction; rows at most `reach` apart), turned to point outward.
void set_normals(std::vector<OutlineSample>& samples, double reach) {
    for (OutlineSample& s : samples) {
        const OutlineSample *above = nullptr, *below = nullptr;
        for (const OutlineSample& o : samples) {
            if (o.axis != s.axis || o.direction != s.direction || std::abs(o.y - s.y) > reach) continue;
            if (o.y > s.y && (!above || o.y < above->y)) above = &o;
            if (o.y < s.y && (!below || o.y > below->y)) below = &o;
        }
        if (!above && !below) {
            s.normal_axis = s.direction;
            s.normal_y = 0;
            continue;
        }
        const OutlineSample& hi = above ? *above : s;
        const OutlineSample& lo = below ? *below : s;
        // The chord (dv, dy) from the lower row to the upper; its perpendicular (dy, -dv), outward
        // when its component along the axis has the edge's direction.
        const double dv = hi.value - lo.value, dy = hi.y - lo.y, len = std::hypot(dv, dy);
        const double sign = s.direction * dy >= 0 ? 1 : -1;
        s.normal_axis = sign * dy / len;
        s.normal_y = -sign * dv / len;
    }
}

}  // namespace

std::vector<OutlineSample> outline_samples(const PhotoSilhouette& front, const PhotoSilhouette& side,
                                           const PhotoMapping& m, double spacing) {
    std::vector<OutlineSample> out;
    const int front_step = std::max(1, int(std::lround(spacing / m.front_scale)));
    for (size_t r = 0; r < front.first.size(); r += size_t(front_step)) {
        if (front.first[r] < 0) continue;
        const double y = (m.front_cy - (double(r) + 0.5)) * m.front_scale;
        // The image's right is the subject's left (+X); an edge pixel's outer side is the edge.
        out.push_back({y, 0, -1, (front.first[r] - m.front_cx) * m.front_scale});
        out.push_back({y, 0, +1, (front.last[r] + 1 - m.front_cx) * m.front_scale});
    }
    // The side photo's rows are the front's through y' = a y + b.
    const int side_step = std::max(1, int(std::lround(spacing * m.a / m.front_scale)));
    for (size_t r = 0; r < side.first.size(); r += size_t(side_step)) {
        if (side.first[r] < 0) continue;
        const double front_row = (double(r) + 0.5 - m.b) / m.a;
        const double y = (m.front_cy - front_row) * m.front_scale;
        const double first = m.side_sign * (side.first[r] - m.side_cz) * m.side_scale;
        const double last = m.side_sign * (side.last[r] + 1 - m.side_cz) * m.side_scale;
        // Whichever side the photo shows, the profile's front is the larger Z.
        out.push_back({y, 2, +1, std::max(first, last)});
        out.push_back({y, 2, -1, std::min(first, last)});
    }
    set_normals(out, 1.5 * spacing);
    return out;
}

}  // namespace kao
