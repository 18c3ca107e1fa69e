// The neck's base ring, and the tube below it closed at its end (see neck_end.h).
#include "face/neck_end.h"
#include <stdexcept>
#include <vector>

namespace kao {

namespace {
constexpr int kSmoothingPassesPerRow = 6;  // of a periodic [1 2 1] / 4 filter around the neck
constexpr double kBottomInset = 0.5;       // the next-to-last row's share of the tube's radius

// Closes the tube's end into a pole on its axis: the last row becomes the last section's centre
// and the row before it that section drawn in toward it, both level with the last row, so the
// surface rounds off over the last spans into a flat bottom whose normal points down the neck
// (G1 at the pole, as at the crown). Needs at least three rows below the ring.
void close_bottom(SplineSurface& net, const NeckRing& ring, int last) {
    const int nu = net.nu(), end = net.nw() - 1;
    if (end - 2 <= last) return;
    Vec3d centre(0.0);
    for (int i = 0; i < nu; ++i) centre += net.control(i, end) / double(nu);
    for (int i = 0; i < nu; ++i) {
        const Vec3d& p = net.control(i, end);
        const Vec3d off = p - centre;
        net.control(i, end - 1) = centre + (off - ring.normal * off.dot(ring.normal)) * kBottomInset;
        net.control(i, end) = centre;
    }
}

}  // namespace

NeckRing neck_ring(const Vec3d& front, const Vec3d& back, const Vec3d& left, const Vec3d& right) {
    Vec3d n = (front - back).cross(left - right);
    if (n.length2() == 0) throw std::invalid_argument("neck ring: the neck landmarks do not span a plane");
    n = n.normalized();
    if (n.y < 0) n = -n;
    return {n, n.dot((front + back + left + right) * 0.25)};
}

SplineSurface with_closed_neck(SplineSurface net, const NeckRing& ring, double ring_w) {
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
    close_bottom(net, ring, last);
    return net;
}

}  // namespace kao
