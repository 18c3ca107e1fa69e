// The head model's openings: boundary loops by edge counting, then named by nearness.
#include "face/head_openings.h"
#include "base/error.h"
#include <algorithm>
#include <limits>
#include <map>
#include <set>

namespace kao {

std::vector<std::vector<int>> boundary_loops(const std::vector<std::array<int, 3>>& triangles) {
    std::map<std::pair<int, int>, int> uses;
    for (const auto& t : triangles)
        for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
    std::map<int, std::vector<int>> next;  // boundary neighbours of each boundary vertex
    for (const auto& [edge, count] : uses)
        if (count == 1) {
            next[edge.first].push_back(edge.second);
            next[edge.second].push_back(edge.first);
        }
    std::set<int> seen;
    std::vector<std::vector<int>> loops;
    for (const auto& [start, unused] : next) {
        if (seen.count(start)) continue;
        std::vector<int> loop{start};
        seen.insert(start);
        for (int at = start;;) {
            int step = -1;
            for (int n : next[at])
                if (!seen.count(n)) {
                    step = n;
                    break;
                }
            if (step < 0) break;
            seen.insert(step);
            loop.push_back(step);
            at = step;
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

namespace {

Vec3d centroid(const HeadModel& m, const std::vector<int>& loop) {
    Vec3d c(0.0);
    for (int v : loop) c += m.vertex(m.neutral, v);
    return c / double(loop.size());
}

}  // namespace

HeadOpenings find_head_openings(const HeadModel& m) {
    const std::vector<std::vector<int>> loops = boundary_loops(m.triangles);
    if (loops.size() < 3) throw RenderError("the head model's mesh has no eye and mouth openings");
    std::set<size_t> taken;
    auto nearest = [&](const Vec3d& at, const char* what) {
        size_t best = 0;
        double best_d = std::numeric_limits<double>::max();
        for (size_t k = 0; k < loops.size(); ++k) {
            const double d = (centroid(m, loops[k]) - at).length();
            if (d < best_d) best = k, best_d = d;
        }
        if (!taken.insert(best).second)
            throw RenderError(std::string("the head model's ") + what + " opening is another opening's loop");
        return loops[best];
    };
    HeadOpenings o;
    const Vec3d mid_l = (m.landmark(m.neutral, "en_l") + m.landmark(m.neutral, "ex_l")) * 0.5;
    const Vec3d mid_r = (m.landmark(m.neutral, "en_r") + m.landmark(m.neutral, "ex_r")) * 0.5;
    o.eye[0] = nearest(mid_l, "left eye's");
    o.eye[1] = nearest(mid_r, "right eye's");
    o.mouth = nearest(m.landmark(m.neutral, "sto"), "mouth's");
    return o;
}

}  // namespace kao
