// The neck's base ring and the tube below it (see neck_end.h).
#include "face/neck_end.h"
#include <stdexcept>
#include <vector>

namespace kao {

namespace {
constexpr int kSmoothingPassesPerRow = 6;  // of a periodic [1 2 1] / 4 filter around the neck
}  // namespace

NeckRing neck_ring(const Vec3d& front, const Vec3d& back, const Vec3d& left, const Vec3d& right) {
    Vec3d n = (front - back).cross(left - right);
    if (n.length2() == 0) throw std::invalid_argument("neck ring: the neck landmarks do not span a plane");
    n = n.normalized();
    if (n.y < 0) n = -n;
    return {n, n.dot((front + back + left + right) * 0.25)};
}

SplineSurface with_tube_neck(SplineSurface net, const NeckRing& ring, double ring_w) {
    const QuarticSpline& w = net.w();
    int last = -1;  // the last row at or above the ring
    while (last + 1 < net.nw() && w.greville(last + 1) <= ring_w) ++last;
    if (last < 1 || last + 1 >= net.nw()) return net;  // no rows below the ring
    const int nu = net.nu();
    double rate = 0;  // the net's mean length per unit w at the ring
    for (int i = 0; i < nu; ++i) rate += (net.control(i, last) - net.control(i, last - 1)).length();
    rate /= nu * (w.greville(last) - w.greville(last - 1));
    // Each row down is the one above smoothed around the neck, so the ring's bumps (where the
    // photo's neck points meet the model's neck) round off toward the cut instead of running down
    // the tube as creases.
    std::vector<Vec3d> section(static_cast<size_t>(nu)), smoothed(static_cast<size_t>(nu));
    for (int i = 0; i < nu; ++i) section[size_t(i)] = net.control(i, last);
    for (int j = last + 1; j < net.nw(); ++j) {
        for (int pass = 0; pass < kSmoothingPassesPerRow; ++pass) {
            for (int i = 0; i < nu; ++i)
                smoothed[size_t(i)] = (section[size_t((i + nu - 1) % nu)] + section[size_t(i)] * 2.0 +
                                       section[size_t((i + 1) % nu)]) * 0.25;
            section.swap(smoothed);
        }
        const Vec3d down = ring.normal * (-rate * (w.greville(j) - w.greville(last)));
        for (int i = 0; i < nu; ++i) net.control(i, j) = section[size_t(i)] + down;
    }
    return net;
}

}  // namespace kao
