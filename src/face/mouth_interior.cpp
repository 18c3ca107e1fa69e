// The mouth's interior: the jaw axis, the oral cavity (an ellipsoid-like closed spline fitted
// behind the lips and shrunk until the skin stays outside it), and the teeth rows (closed tubes
// of a rounded-box section swept along the dental arch, stepped back until the skin hides them).
#include "face/mouth_interior.h"
#include "face/face_layout.h"
#include <algorithm>
#include <cmath>

namespace kao {

namespace {

std::vector<double> uniform_breaks(int spans) {
    std::vector<double> b;
    for (int k = 0; k <= spans; ++k) b.push_back(double(k) / spans);
    return b;
}

// A signed power that squares a circle toward a rounded box (e < 1).
double squared(double c, double e) { return std::copysign(std::pow(std::abs(c), e), c); }


struct Ellipsoid {
    Vec3d center, radii;
    double level(const Vec3d& p) const {  // < 1 inside
        const Vec3d d = p - center;
        return d.x * d.x / (radii.x * radii.x) + d.y * d.y / (radii.y * radii.y) + d.z * d.z / (radii.z * radii.z);
    }
};

SplineSurface ellipsoid_surface(const Ellipsoid& e) {
    SplineSurface s(QuarticSpline(uniform_breaks(8), true), QuarticSpline(uniform_breaks(6), false));
    for (int j = 0; j < s.nw(); ++j)
        for (int i = 0; i < s.nu(); ++i) {
            const double th = 2 * kPi * s.u().greville(i), ph = kPi * s.w().greville(j);
            const double sp = j == 0 || j == s.nw() - 1 ? 0.0 : std::sin(ph);
            s.control(i, j) = e.center + Vec3d(e.radii.x * sp * std::cos(th), e.radii.y * std::cos(ph),
                                               e.radii.z * sp * std::sin(th));
        }
    return s;
}

// The skin around the mouth, sampled on a grid of the layout (corners +- 15 degrees, from the
// subnasale to the menton).
std::vector<Vec3d> mouth_skin(const std::function<Vec3d(double, double)>& skin) {
    const FaceLayout& l = face_layout();
    const double u0 = l.node.at("ch_r").x - 15.0 / 360, u1 = l.node.at("ch_l").x + 15.0 / 360;
    const double w0 = l.node.at("sn").y, w1 = l.node.at("me").y;
    std::vector<Vec3d> out;
    for (int j = 0; j <= 40; ++j)
        for (int i = 0; i <= 40; ++i) out.push_back(skin(u0 + (u1 - u0) * i / 40, w0 + (w1 - w0) * j / 40));
    return out;
}

// A tube of rounded-box section (`thickness` deep, `height` tall, its top at `top`) along `curve`,
// its front face on the curve.
SplineSurface tooth_row(const ArchCurve& curve, double top, double height, double thickness) {
    SplineSurface s(QuarticSpline(uniform_breaks(8), true), QuarticSpline(uniform_breaks(8), false));
    for (int j = 0; j < s.nw(); ++j) {
        const double a = 2 * s.w().greville(j) - 1;  // -1 .. 1 along the arch
        const Vec3d arch = curve.point(a);
        const Vec3d tangent = curve.tangent(a).normalized();
        const Vec3d outward(-tangent.z, 0, tangent.x);
        for (int i = 0; i < s.nu(); ++i) {
            const double th = 2 * kPi * s.u().greville(i);
            const Vec3d c = arch - outward * (0.5 * thickness) + Vec3d(0, top - 0.5 * height, 0);
            s.control(i, j) = c + outward * (0.5 * thickness * squared(std::cos(th), 0.4)) +
                              Vec3d(0, 0.5 * height * squared(std::sin(th), 0.4), 0);
        }
    }
    return s;
}

// The skin samples binned by (x, y) in square cells twice `reach` wide, so that every sample
// within `reach` of a point seen from the front lies in its cell's 3 x 3 block whatever the
// rounding (the face is rebuilt every frame of an animated shot, and each placement step asks
// this of every tooth sample: the same answers as testing every skin sample).
class SkinFront {
public:
    SkinFront(const std::vector<Vec3d>& skin, double reach) : reach_(reach), cell_(2.0 * reach) {
        for (const Vec3d& p : skin) bounds_.extendBy(Vec2d(p.x, p.y));
        if (skin.empty()) return;
        nx_ = index(bounds_.max.x, bounds_.min.x) + 1;
        ny_ = index(bounds_.max.y, bounds_.min.y) + 1;
        cells_.resize(size_t(nx_) * size_t(ny_));
        for (const Vec3d& p : skin)
            cells_[size_t(index(p.x, bounds_.min.x)) + size_t(nx_) * size_t(index(p.y, bounds_.min.y))].push_back(p);
    }
    // Whether a skin sample lies within `reach` of q in x and in y, and behind it (smaller z).
    bool behind(const Vec3d& q) const {
        if (cells_.empty()) return false;
        const int64_t cx = index(q.x, bounds_.min.x), cy = index(q.y, bounds_.min.y);
        for (int64_t y = std::max<int64_t>(0, cy - 1); y <= std::min<int64_t>(ny_ - 1, cy + 1); ++y)
            for (int64_t x = std::max<int64_t>(0, cx - 1); x <= std::min<int64_t>(nx_ - 1, cx + 1); ++x)
                for (const Vec3d& p : cells_[size_t(x) + size_t(nx_) * size_t(y)])
                    if (std::abs(p.x - q.x) < reach_ && std::abs(p.y - q.y) < reach_ && p.z < q.z) return true;
        return false;
    }

private:
    int64_t index(double v, double lo) const {
        return int64_t(std::floor(std::clamp((v - lo) / cell_, -2.0, 1e9)));
    }
    double reach_, cell_;
    Imath::Box2d bounds_;
    int64_t nx_ = 0, ny_ = 0;
    std::vector<std::vector<Vec3d>> cells_;
};

// A tooth-row sample is interference when some skin sample at nearly the same place seen from
// the front (x, y within the reach) lies behind it: there the tooth would show through the skin.
int teeth_in_front(const SkinFront& skin, const SplineSurface& row) {
    int count = 0;
    for (int j = 0; j <= 16; ++j)
        for (int i = 0; i < 16; ++i) count += skin.behind(row.evaluate(i / 16.0, j / 16.0));
    return count;
}

}  // namespace

Vec3d ArchCurve::point(double a) const {
    const double x = half_width * a, x2 = x * x;
    return Vec3d(front.x + x, 0, front.z - curvature * x2 - quartic * x2 * x2);
}

Vec3d ArchCurve::tangent(double a) const {
    const double x = half_width * a;
    return Vec3d(half_width, 0, -(2 * curvature * x + 4 * quartic * x * x * x) * half_width);
}

double ArchCurve::depth() const { return front.z - point(1).z; }

DentalArch arch_from_corners(const Vec3d& ch_l, const Vec3d& ch_r, const Vec3d& sto, const TeethParameters& t) {
    DentalArch arch;
    arch.width = (ch_l - ch_r).length();
    const double w = arch.width, thick = t.thickness * w;
    const double half = 0.5 * t.arch_width * w, depth = t.arch_depth * w;
    const Vec3d front(0.5 * (ch_l.x + ch_r.x), sto.y, sto.z - t.depth * w);
    const double lower_half = kLowerRowScale * half;
    arch.upper = {front + Vec3d(0, -kUpperEdgeBelowLips * w, 0), half, depth / (half * half), 0};
    arch.lower = {front + Vec3d(0, -kLowerEdgeBelowLips * w, -kLowerRowBehind * thick), lower_half,
                  kLowerRowScale * depth / (lower_half * kLowerRowScale * half), 0};
    return arch;
}

JawAxis jaw_axis(const Vec3d& t_l, const Vec3d& t_r, double face_width) {
    JawAxis j;
    j.point = (t_l + t_r) * 0.5 + Vec3d(0, -0.06 * face_width, 0.04 * face_width);
    j.direction = (t_l - t_r).normalized();
    return j;
}

namespace {

double smoothstep(double a, double b, double x) {
    const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

}  // namespace

namespace {

// The jaw weight's two factors: down the face (w) and around the head (u).
struct JawBand {
    double seam, chin, neck;
    JawBand() {
        const FaceLayout& l = face_layout();
        seam = l.node.at("sto").y;
        chin = l.node.at("sl").y;
        neck = l.node.at("me").y;
    }
    double down(double w) const { return smoothstep(seam, chin, w) * (1 - smoothstep(neck + 0.03, neck + 0.15, w)); }
    static double around(double u) { return 1 - smoothstep(75, 110, degrees(std::abs(face_angle(u)))); }
};

const JawBand& jaw_band() {
    static const JawBand band;
    return band;
}

}  // namespace

double jaw_weight(double u, double w) { return jaw_band().down(w) * JawBand::around(u); }

void turn_jaw(SplineSurface& s, const JawAxis& jaw, double angle) {
    if (angle == 0) return;
    const JawBand& band = jaw_band();
    for (int j = 0; j < s.nw(); ++j) {
        const double down = band.down(s.w().greville(j));
        if (down == 0) continue;
        for (int i = 0; i < s.nu(); ++i) {
            const double k = down * JawBand::around(s.u().greville(i));
            if (k > 0) s.control(i, j) = jaw.turn(s.control(i, j), angle * k);
        }
    }
}

MouthInterior build_mouth_interior(const DentalArch& arch, const JawAxis& jaw, double jaw_angle,
                                   const TeethParameters& t, const std::function<Vec3d(double, double)>& skin) {
    const double width = arch.width, thick = t.thickness * width;
    const Vec3d front = arch.upper.front + Vec3d(0, kUpperEdgeBelowLips * width, 0);  // at the lips' meeting line
    Ellipsoid e{front + Vec3d(0, -0.05 * width, -0.5 * thick - 0.6 * width), Vec3d(0.6, 0.5, 0.6) * width};
    const std::vector<Vec3d> samples = mouth_skin(skin);
    MouthInterior m{ellipsoid_surface(e), {}, 0, 0};
    for (int step = 0; step < 30; ++step) {
        m.interference_samples = 0;
        for (const Vec3d& p : samples) m.interference_samples += e.level(p) < 1.05;
        if (m.interference_samples == 0) break;
        e.radii = Vec3d(e.radii.x * 0.95, e.radii.y * 0.95, e.radii.z);
        e.center.z -= 0.02 * width;
    }
    m.cavity = ellipsoid_surface(e);
    if (!t.enabled) return m;
    const double h = t.height * width;
    const SkinFront skin_front(samples, 0.03 * width);
    // Both rows step back together until the skin hides them (at most 0.3 mouth widths).
    for (int step = 0; step <= 15; ++step) {
        const Vec3d back(0, 0, -0.02 * width * step);
        ArchCurve upper = arch.upper, lower = arch.lower;
        upper.front += back;
        lower.front += back;
        m.teeth[0] = tooth_row(upper, upper.front.y + h, h, thick);
        SplineSurface row = tooth_row(lower, lower.front.y, h, thick);
        for (int j = 0; j < row.nw(); ++j)
            for (int i = 0; i < row.nu(); ++i) row.control(i, j) = jaw.turn(row.control(i, j), jaw_angle);
        m.teeth[1] = std::move(row);
        m.teeth_interference_samples = teeth_in_front(skin_front, *m.teeth[0]) + teeth_in_front(skin_front, *m.teeth[1]);
        if (m.teeth_interference_samples == 0) break;
    }
    return m;
}

}  // namespace kao
