// Photo projection [S4.8]: the face's skin coloured by its front and side photographs projected
// back in parallel, each skin patch from the photo the face's PhotoChoice gives it (front, side
// or a blend, chosen once per face from the skin as photographed and blended across a band of
// patches at the seams between choices: face/photo_choice.h).
// The side photo shows one side of the subject (ShownSide); it is a parallel projection along X,
// so a point on the far side reads the pixel of its mirror image on the shown side: the far side
// takes the shown side's colours mirrored, as a symmetric face allows (the neck's and the back of
// the head's far halves included).
// No smearing: where the surface reaches past the photographed head's outline (the back of the
// neck on the side photo, say), the lookup is held inside the photo's silhouette on that row
// (PhotoSilhouette; a photo without a plain background has none and is read as it is), so the
// background never shows on the skin. And where a photo sees the skin edge-on (the back of the
// head on the side photo), one pixel covers a long strip of skin and each pixel row along the
// outline would streak across it; there the lookup is averaged along the outline's direction in
// the photo (perpendicular to the normal's projection), over up to kGrazingBlurPx pixels as the
// normal turns from the photo's axis, so the strips blend into a smooth gradient.
// The point is the hit's reference position (Pref: the skin as photographed), so the texture stays
// on the skin when lids, lips or expressions move it. It is a texture, not a shader: the skin
// shader (shaders/skin) shows it as it is or uses it as its albedo. The photos' own baked
// lighting stays in the colour either way.
#pragma once
#include "face/outline.h"
#include "face/photo_choice.h"
#include "face/photo_reconstruction.h"
#include "image/image.h"
#include "render/shader.h"
#include <memory>

namespace kao {

// One photo and, optionally, its subject's extent per row (empty: the whole row).
struct ProjectedPhoto {
    std::shared_ptr<const Image> image;
    PhotoSilhouette silhouette;
    // The pixel to read for (x, y): x held at least kInsideMarginPx inside the row's silhouette.
    Vec2d inside(const Vec2d& px) const;
    Vec3f color(const Vec2d& px) const { return image->bilinear(inside(px).x, inside(px).y); }
    // The mean over a segment of `radius_px` either side of px along the unit `along`.
    Vec3f color(const Vec2d& px, const Vec2d& along, double radius_px) const;
    static constexpr double kInsideMarginPx = 1.5;  // past the anti-aliased edge pixels
};

constexpr double kGrazingBlurPx = 8.0;   // the average's half length where a photo sees the skin edge-on
constexpr double kGrazingCosine = 0.5;   // it starts where the normal is 60 degrees from the photo's axis

class PhotoProjection {
public:
    // `first_patch`: the world network's index of the face's first skin patch (the choice's
    // patch 0); patches outside the choice's grid take its `everywhere` weight.
    PhotoProjection(ProjectedPhoto front, ProjectedPhoto side, PhotoMapping mapping, const Mat4d& world_to_face,
                    std::shared_ptr<const PhotoChoice> choice, uint32_t first_patch = 0);
    // The photos' colour at the hit's reference point (scene-linear).
    Vec3f color(const ShadingPoint& sp) const;
    // The front photo's weight there (the side photo's is one minus it).
    double front_weight(const ShadingPoint& sp) const;
    // The front (or side) photo's colour at face-frame point p whose unit normal is n, averaged
    // along the outline's direction where the photo sees the skin edge-on.
    Vec3f photo_color(bool front, const Vec3d& p, const Vec3d& n) const;

private:
    ProjectedPhoto front_, side_;
    PhotoMapping mapping_;
    Mat4d world_to_face_;
    std::shared_ptr<const PhotoChoice> choice_;
    uint32_t first_patch_;
};

}  // namespace kao
