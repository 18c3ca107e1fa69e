// The fitted head's insides: eyeball spheres through its lid margins, the dental arch along its
// lips' inner line, both on the identity-only head and moved by the nearby feature points' misfit.
#include "face/head_interior.h"
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace kao {

EyeSphere sphere_through_ring(const std::vector<Vec3d>& ring, double radius) {
    Vec3d c(0.0);
    for (const Vec3d& p : ring) c += p;
    c = c / double(ring.size()) - Vec3d(0, 0, 0.5 * radius);
    for (int step = 0; step < 30; ++step) {
        Eigen::MatrixXd J(ring.size(), 3);
        Eigen::VectorXd r(ring.size());
        for (size_t k = 0; k < ring.size(); ++k) {
            const Vec3d d = ring[k] - c;
            const double n = std::max(d.length(), 1e-12);
            J.row(long(k)) << -d.x / n, -d.y / n, -d.z / n;
            r[long(k)] = n - radius;
        }
        const Eigen::Vector3d delta = J.colPivHouseholderQr().solve(-r);
        c += Vec3d(delta[0], delta[1], delta[2]);
    }
    return {c, radius};
}

namespace {

// The fitted head's similarity applied to the model's identity-only shape.
struct SkullPoints {
    const HeadModel& model;
    const FittedHead& fit;
    Eigen::VectorXd shape;  // identity only
    Eigen::VectorXd posed;  // identity and the fitted expressions: the head as photographed
    SkullPoints(const HeadModel& m, const FittedHead& f)
        : model(m), fit(f), shape(m.shape(f.identity, Eigen::VectorXd())), posed(m.shape(f.identity, f.expression)) {}
    Vec3d vertex(int v) const { return fit.to_world(model.vertex(shape, v)); }
    Vec3d landmark(const std::string& name) const { return fit.to_world(model.landmark(shape, name)); }
    std::vector<Vec3d> ring(const std::vector<int>& loop) const {
        std::vector<Vec3d> out;
        for (int v : loop) out.push_back(vertex(v));
        return out;
    }
    // How far the named feature points lie from the photographed head, per axis over the points
    // that know it (0 on an axis none knows).
    Vec3d misfit(const std::vector<FeaturePoint>& points, std::initializer_list<const char*> names) const {
        Vec3d sum(0.0), count(0.0);
        for (const char* name : names)
            for (const FeaturePoint& p : points)
                if (p.name == name) {
                    const Vec3d d = p.position - fit.to_world(model.landmark(posed, name));
                    for (int a = 0; a < 3; ++a)
                        if (p.known & (1u << a)) sum[a] += d[a], count[a] += 1;
                }
        for (int a = 0; a < 3; ++a) sum[a] = count[a] > 0 ? sum[a] / count[a] : 0.0;
        return sum;
    }
};

// The ring split at its two extreme-x vertices (the mouth's inner corners) into its upper and
// lower chains.
void split_ring(const std::vector<Vec3d>& ring, std::vector<Vec3d>& upper, std::vector<Vec3d>& lower) {
    size_t lo = 0, hi = 0;
    for (size_t k = 0; k < ring.size(); ++k) {
        if (ring[k].x < ring[lo].x) lo = k;
        if (ring[k].x > ring[hi].x) hi = k;
    }
    std::vector<Vec3d> a, b;
    for (size_t k = std::min(lo, hi); k <= std::max(lo, hi); ++k) a.push_back(ring[k]);
    for (size_t k = std::max(lo, hi); k != std::min(lo, hi) + ring.size(); ++k) b.push_back(ring[k % ring.size()]);
    b.push_back(ring[std::min(lo, hi)]);
    double ya = 0, yb = 0;
    for (const Vec3d& p : a) ya += p.y / double(a.size());
    for (const Vec3d& p : b) yb += p.y / double(b.size());
    upper = ya > yb ? a : b;
    lower = ya > yb ? b : a;
}

// One chain's front (its most forward point near the midline `mid_x`) and its curve's curvature
// there: drop = c (x - mid_x)^2 in least squares over its inner 70%.
struct ChainFront {
    double z = -1e300, curvature = 0;
};
ChainFront chain_front(const std::vector<Vec3d>& chain, double mid_x, double half) {
    ChainFront f;
    for (const Vec3d& p : chain)
        if (std::abs(p.x - mid_x) < 0.15 * half) f.z = std::max(f.z, p.z);
    double num = 0, den = 0;
    for (const Vec3d& p : chain) {
        const double x = p.x - mid_x;
        if (std::abs(x) > 0.7 * half) continue;
        num += (f.z - p.z) * x * x;
        den += x * x * x * x;
    }
    f.curvature = den > 0 ? std::max(0.0, num / den) : 0.0;
    return f;
}

ArchCurve arch_curve(const Vec3d& front, double half, double depth, double curvature) {
    const double quartic = std::max(0.0, (depth - curvature * half * half) / (half * half * half * half));
    return {front, half, curvature, quartic};
}

DentalArch arch_of(const SkullPoints& skull, const std::vector<FeaturePoint>& points, const TeethParameters& t) {
    const Vec3d ch_l = skull.landmark("ch_l"), ch_r = skull.landmark("ch_r"), sto = skull.landmark("sto");
    DentalArch arch;
    arch.width = (ch_l - ch_r).length();
    const double w = arch.width, thick = t.thickness * w, mid_x = 0.5 * (ch_l.x + ch_r.x);
    const std::vector<Vec3d> ring = skull.ring(skull.model.openings.mouth);
    std::vector<Vec3d> upper, lower;
    split_ring(ring, upper, lower);
    double x0 = ring[0].x, x1 = ring[0].x;
    for (const Vec3d& p : ring) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    const double ring_half = 0.5 * (x1 - x0);
    const ChainFront up = chain_front(upper, mid_x, ring_half), down = chain_front(lower, mid_x, ring_half);
    const Vec3d shift = skull.misfit(points, {"ch_l", "ch_r", "sto"});
    const Vec3d upper_front(mid_x, sto.y - kUpperEdgeBelowLips * w, up.z - t.lip_gap * w);
    const Vec3d lower_front(mid_x, sto.y - kLowerEdgeBelowLips * w,
                            std::min(down.z - t.lip_gap * w, upper_front.z - kLowerRowBehind * thick));
    const double half = 0.5 * t.arch_width * w, depth = t.arch_depth * w;
    arch.upper = arch_curve(upper_front + shift, half, depth, up.curvature);
    arch.lower = arch_curve(lower_front + shift, kLowerRowScale * half, kLowerRowScale * depth, down.curvature);
    return arch;
}

}  // namespace

HeadInterior head_interior(const HeadModel& model, const FittedHead& fit, const std::vector<FeaturePoint>& points,
                           const FaceParameters& params) {
    const SkullPoints skull(model, fit);
    HeadInterior out;
    const double radius = params.eyes.model_radius_cm * fit.scale;
    for (int k = 0; k < 2; ++k) {
        out.eyes[k] = sphere_through_ring(skull.ring(model.openings.eye[k]), radius);
        out.eyes[k].center += k == 0 ? skull.misfit(points, {"en_l", "ex_l"}) : skull.misfit(points, {"en_r", "ex_r"});
    }
    out.dental_arch = arch_of(skull, points, params.teeth);
    return out;
}

}  // namespace kao
