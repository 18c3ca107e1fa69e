// The openings' regions per grid: a map from the grid's knots to its regions, under a mutex.
#include "face/grid_openings.h"
#include <map>
#include <mutex>
#include <tuple>
#include <utility>

namespace kao {

namespace {

// What opening_regions reads of a grid: the breaks of its two splines and whether each closes.
struct GridKnots {
    std::vector<double> u, w;
    bool u_periodic = false, w_periodic = false;

    bool operator<(const GridKnots& o) const {
        return std::tie(u, w, u_periodic, w_periodic) < std::tie(o.u, o.w, o.u_periodic, o.w_periodic);
    }
};

}  // namespace

const std::vector<OpeningRegion>& grid_opening_regions(const SplineSurface& fine) {
    static std::mutex mutex;
    static std::map<GridKnots, const std::vector<OpeningRegion>> regions;  // a map's entries never move
    GridKnots key{fine.u().breaks(), fine.w().breaks(), fine.u().periodic(), fine.w().periodic()};
    const std::lock_guard<std::mutex> lock(mutex);
    auto found = regions.find(key);
    if (found == regions.end()) found = regions.emplace(std::move(key), opening_regions(fine)).first;
    return found->second;
}

}  // namespace kao
