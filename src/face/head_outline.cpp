// Outline samples: photo rows to world heights and edges.
#include "face/head_outline.h"
#include <algorithm>
#include <cmath>

namespace kao {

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
    return out;
}

}  // namespace kao
