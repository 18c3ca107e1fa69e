// Eyes: the corner placement, interference sampling over the eye's neighbourhood of the
// surface, and stepping the eyeball back along the face's axis until the skin is clear.
#include "face/eyes.h"
#include "face/face_layout.h"
#include <cmath>
#include <vector>

namespace kao {

namespace {

// The parameter box around one eye where skin can meet the eyeball: from the brow to below the
// orbit, from the nose's side to beyond the outer corner.
struct EyeRegion {
    double u0, u1, w0, w1;
};

EyeRegion eye_region(const std::string& side) {
    const FaceLayout& l = face_layout();
    const double a = l.node.at("en_" + side).x, b = l.node.at("ex_" + side).x;
    const double lo = std::min(a, b), hi = std::max(a, b), pad = 0.6 * (hi - lo);
    return {lo - pad, hi + pad, l.node.at("sci_" + side).y, l.node.at("or_" + side).y + 0.03};
}

// Skin samples over the eye's neighbourhood: a 49 x 49 grid in parameter space.
std::vector<Vec3d> skin_samples(const SkinFunction& s, const std::string& side,
                                const std::function<bool(double, double)>& ignore = {}) {
    const EyeRegion r = eye_region(side);
    constexpr int kSteps = 48;
    std::vector<Vec3d> out;
    out.reserve((kSteps + 1) * (kSteps + 1));
    for (int j = 0; j <= kSteps; ++j)
        for (int i = 0; i <= kSteps; ++i) {
            const double u = r.u0 + (r.u1 - r.u0) * i / kSteps, w = r.w0 + (r.w1 - r.w0) * j / kSteps;
            if (!ignore || !ignore(u, w)) out.push_back(s(u, w));
        }
    return out;
}

int count_inside(const std::vector<Vec3d>& samples, const Eyeball& eye, double clearance) {
    int inside = 0;
    for (const Vec3d& p : samples) inside += (p - eye.center).length() < eye.radius + clearance;
    return inside;
}

}  // namespace

int eye_interference(const SkinFunction& s, const Eyeball& eye, double clearance) {
    return count_inside(skin_samples(s, eye.side), eye, clearance);
}

EyeSphere eyeball_from_corners(const Vec3d& en, const Vec3d& ex, const EyeParameters& params) {
    EyeSphere s;
    s.radius = params.radius_per_eye_width * (ex - en).length();
    s.center = (en + ex) * 0.5 - Eyeball().forward * (params.depth_per_radius * s.radius);
    return s;
}

Eyeball place_eyeball(const SkinFunction& s, const std::string& side, const EyeSphere& start,
                      const EyeParameters& params, const std::function<bool(double, double)>& ignore) {
    Eyeball e;
    e.side = side;
    e.radius = start.radius;
    e.center = start.center;
    const double clearance = params.clearance_per_radius * e.radius;
    // Step back until no skin sample is inside (at most two radii).
    const std::vector<Vec3d> samples = skin_samples(s, side, ignore);
    for (int step = 0; step < 40 && (e.interference_samples = count_inside(samples, e, clearance)) > 0; ++step)
        e.center -= e.forward * (0.05 * e.radius);
    return e;
}

}  // namespace kao
