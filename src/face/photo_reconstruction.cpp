// Photo reconstruction [S4.3]: the y' = a*y + b fit, then every landmark's coordinates from the
// photo(s) that show it; the hidden side's depth from the mirror partner.
#include "face/photo_reconstruction.h"
#include "base/error.h"
#include "face/landmarks.h"
#include <cmath>
#include <cstdio>

namespace kao {

namespace {

// Front photo pixel -> world X, Y (pixels, +Y up, when uncalibrated).
struct FrontMap {
    double s = 1, cx = 0, cy = 0;
    double x(double px) const { return (px - cx) * s; }
    double y(double py) const { return (cy - py) * s; }
};

// Side photo pixel -> world Z, through the fit when the side photo has no scale of its own.
struct SideMap {
    double s = 1, cz = 0, sign = 1;
    double z(double pz) const { return sign * (pz - cz) * s; }
};

void fit_heights(const FacePhotos& photos, const std::string& source, PhotoReconstruction& r) {
    double n = 0, sy = 0, syp = 0, syy = 0, syyp = 0;
    for (const auto& [name, f] : photos.front.points) {
        const auto s = photos.side.points.find(name);
        if (s == photos.side.points.end()) continue;
        n += 1;
        sy += f.y;
        syp += s->second.y;
        syy += f.y * f.y;
        syyp += f.y * s->second.y;
    }
    const double det = n * syy - sy * sy;
    if (n < 2 || !(std::abs(det) > 1e-12 * std::max(1.0, syy * n)))
        throw InputError(source, "/photos",
                         "expected at least two feature points at different heights on both photos "
                         "(S4.3 fits the side photo's heights to the front's), got " +
                             std::to_string(int(n)));
    r.a = (n * syyp - sy * syp) / det;
    r.b = (syp - r.a * sy) / n;
    if (!(r.a > 0))
        throw InputError(source, "/photos/side", "expected the side photo upright like the front photo (y' = a*y + b with a > 0), got a = " +
                                                     std::to_string(r.a));
}

}  // namespace

const FeaturePoint* PhotoReconstruction::find(const std::string& name) const {
    for (const FeaturePoint& p : points)
        if (p.name == name) return &p;
    return nullptr;
}

PhotoReconstruction reconstruct_points(const FacePhotos& photos, const std::string& source,
                                       const ReconstructionOptions& options) {
    PhotoReconstruction r;
    fit_heights(photos, source, r);
    FrontMap fm;
    if (photos.front.calibration) {
        fm.s = photos.front.calibration->units_per_pixel;
        fm.cx = photos.front.calibration->origin_px.x;
        fm.cy = photos.front.calibration->origin_px.y;
    }
    SideMap sm;
    sm.sign = photos.shows == ShownSide::Right ? 1.0 : -1.0;
    if (photos.side.calibration && photos.front.calibration) {
        sm.s = photos.side.calibration->units_per_pixel;
        sm.cz = photos.side.calibration->origin_px.x;
    } else {
        sm.s = fm.s / r.a;  // one side pixel is 1/a front pixels
    }
    r.mapping = PhotoMapping{fm.s, fm.cx, fm.cy, sm.s, sm.cz, sm.sign, r.a, r.b};
    // The mid-sagittal plane: the mean X of the medial points on the front photo.
    int medial = 0;
    for (const auto& [name, f] : photos.front.points) {
        const auto l = find_landmark(name);
        if (l && l->side == Side::Medial) {
            r.midline_x += fm.x(f.x);
            ++medial;
        }
    }
    if (medial > 0) r.midline_x /= medial;

    for (const Landmark& l : landmark_table()) {
        const auto f = photos.front.points.find(l.name);
        const auto s = photos.side.points.find(l.name);
        const bool on_front = f != photos.front.points.end(), on_side = s != photos.side.points.end();
        if (!on_front && !on_side) continue;
        FeaturePoint p{l.name, Vec3d(0.0), 0, 0, false};
        if (on_front) {
            p.position.x = fm.x(f->second.x);
            p.position.y = fm.y(f->second.y);
            p.known |= kKnownX | kKnownY;
        }
        if (on_side) {
            p.position.z = sm.z(s->second.x);
            p.known |= kKnownZ;
            if (!on_front) {
                p.position.y = fm.y((s->second.y - r.b) / r.a);
                p.known |= kKnownY;
                if (l.side == Side::Medial) {
                    p.position.x = r.midline_x;
                    p.known |= kKnownX;
                }
            } else {
                p.residual = std::abs(s->second.y - (r.a * f->second.y + r.b)) / r.a;
                if (p.residual > options.residual_warning_px) {
                    char buf[160];
                    std::snprintf(buf, sizeof buf,
                                  "%s: the side photo puts it %.1f px (front-photo pixels) off the height the front photo gives",
                                  l.name.c_str(), p.residual);
                    r.warnings.push_back(buf);
                }
            }
        }
        r.points.push_back(p);
    }
    // Bilateral points seen on one photo only: the missing coordinate from the mirror partner.
    for (FeaturePoint& p : r.points) {
        if (p.known == kKnownAll) continue;
        const FeaturePoint* m = r.find(mirror_landmark(p.name));
        if (!m || m == &p) continue;
        if (!(p.known & kKnownZ) && (m->known & kKnownZ) && (m->known & kKnownX)) {
            p.position.z = m->position.z;
            p.known |= kKnownZ;
            p.mirrored = true;
        } else if (!(p.known & kKnownX) && (m->known & kKnownX)) {
            p.position.x = 2 * r.midline_x - m->position.x;
            p.known |= kKnownX;
            p.mirrored = true;
        }
    }
    return r;
}

}  // namespace kao
