// Photo choice [S4.8]: "per patch, the colour comes from the front image, the side image, or a mix
// of both". Computed once per face from the skin as photographed (the reference surface, Pref),
// so it never changes while the face moves:
//   1. each skin patch's choice from its mean normal (area-weighted, face frame: +Z toward the
//      front camera, X toward the side camera), by the normal's heading round the head (its
//      horizontal part's angle from +Z: which camera faces it more squarely): within
//      kFrontWithinDeg the front photo, beyond kSideBeyondDeg the side photo (the sides and the
//      back of the head), in between a blend whose front weight falls linearly with the angle;
//      a patch facing (nearly) straight up or down, which both photos see edge-on (the crown,
//      under the chin), the side photo, as the back of the head it joins; below the chin (the
//      neck region, photo_regions.h) the side photo: it sees the neck whole, where the front
//      photo sees its sides edge-on and the chin in the way (the throat, edge-on to the side
//      photo, is read through the projection's grazing average: no streaks);
//   2. the face file's regions override that (a later region wins);
//   3. the band: each patch's front weight is the midpoint of the largest function at most the
//      targets and the smallest at least them that change by at most 1 / band_patches between
//      neighbouring patches (the McShane-Whitney envelopes on the patch grid). Where the targets
//      already change that slowly they are kept exactly; at a seam between choices the weight
//      runs from one to the other over about band_patches patches on each side;
//   4. within a patch, the front weight is interpolated bilinearly from the patch's corners, each
//      corner the mean of the patches meeting there, so the weight is continuous across borders:
//      no seam in the render.
#pragma once
#include "face/face_parameters.h"
#include "face/face_surface.h"
#include "surface/biquartic_patch.h"
#include <vector>

namespace kao {

constexpr double kFrontWithinDeg = 40.0;  // a patch facing the front camera this closely: front
constexpr double kSideBeyondDeg = 65.0;   // a patch turned away from it this far: side
constexpr double kUpOrDown = 0.3;         // a normal whose horizontal part is shorter: side

// The skin patches as photographed on their parameter grid: span (ku, kw) at ku + spans_u * kw,
// u periodic (around the head), w from the crown's pole (0) to the neck (1); the breaks are the
// face layout's parameters of the spans' borders.
struct SkinGrid {
    std::vector<BiquarticPatch> patches;
    std::vector<double> u_breaks, w_breaks;
    int spans_u() const { return int(u_breaks.size()) - 1; }
    int spans_w() const { return int(w_breaks.size()) - 1; }
};

// A built face's skin as photographed (its reference patches, without the mouth's interior).
SkinGrid photographed_skin(const FaceSurface& face);

// A patch's area-weighted mean normal (unit; orientation as Pu x Pw).
Vec3d mean_normal(const BiquarticPatch& p);
// The choice for a patch whose outward mean normal (face frame) is `n`.
PhotoSource source_by_normal(const Vec3d& n);
// Its front weight: 1 front, 0 side, in between linear in the heading's angle from +Z.
double front_weight_by_normal(const Vec3d& n);

class PhotoChoice {
public:
    // One photo everywhere (no grid): every patch's front weight is 1 (Front), 0 (Side) or 0.5.
    static PhotoChoice everywhere(PhotoSource source);

    size_t patch_count() const { return source_.size(); }
    int spans_u() const { return spans_u_; }
    int spans_w() const { return spans_w_; }
    PhotoSource source(size_t patch) const { return source_[patch]; }
    double target(size_t patch) const { return target_[patch]; }         // before the band
    double patch_weight(size_t patch) const { return weight_[patch]; }   // after the band
    // The front photo's weight at (u, w) in [0, 1]^2 of a skin patch (the side photo's is one
    // minus it); a patch outside the grid gets the `everywhere` weight.
    double front_weight(size_t patch, double u, double w) const;

private:
    friend PhotoChoice choose_photos(const SkinGrid& grid, const TextureParameters& params);
    int spans_u_ = 0, spans_w_ = 0;
    std::vector<PhotoSource> source_;
    std::vector<double> target_, weight_;
    std::vector<double> corner_;  // (spans_u) x (spans_w + 1), periodic in u
    double outside_ = 1.0;
};

PhotoChoice choose_photos(const SkinGrid& grid, const TextureParameters& params);

}  // namespace kao
