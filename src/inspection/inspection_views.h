// The inspection pictures' views (kao build --inspect): the square shot that frames the built head
// from a direction, where it looks, the face rendered in such a shot (the one renderer of the
// model renders, the photo-choice renders, the turntable and the expression sheet's tiles), and a
// rendered film as an image to draw into or tile. Shared by the model renders, the zebra, the
// reference heat maps, the turntable and the expression sheet.
#pragma once
#include "face/face_surface.h"
#include "io/decoded_photos.h"
#include "image/film.h"
#include "image/image.h"
#include "scene/shot.h"
#include "shaders/photo_projection.h"
#include <memory>

namespace kao {

const Vec3f kInspectionBackground(0.18f, 0.18f, 0.18f);
// The model renders' three-quarter view direction (the subject's left, a little from above).
const Vec3d kThreeQuarterView(0.7, 0.25, 0.7);

// The feature points' centre: where the head renders look.
Vec3d points_centre(const FaceSurface& s);
// The middle of the face between the cheekbones and the nose tip: where the close views look.
Vec3d face_centre(const FaceSurface& s);

// The head's height, vertex to chin, of the face built as `s`: what view_shot frames.
double head_height(const FaceSurface& s);

// A square 640 px shot looking at `centre` from direction `dir`, lit from about there, its frame
// `height` times the head's height (vertex to chin; `head`: head_height).
Shot view_shot(const FaceInstance& face, const FaceSurface& s, const Vec3d& centre, const Vec3d& dir, double height);
Shot view_shot(const FaceInstance& face, double head, const Vec3d& centre, const Vec3d& dir, double height);

// The film's display window over a flat background (scene-linear).
Image film_image(const Film& film, const Vec3f& background = kInspectionBackground);

// `view` (a view_shot) with the face built as `s` in it, its skin as `skin` says: what
// render_face_view renders.
Shot face_view_shot(Shot view, const FaceInstance& face, std::shared_ptr<const FaceSurface> s, SkinShading skin);

// [Fig. 11/19] The face built as `s` rendered in `view` (a view_shot, its format the picture's
// size), its skin as `skin` says (Photo: the photos as they are, to compare; Lit: as a shot
// renders it); with `projection`, the skin shows that projection of colours instead (photo mode).
Image render_face_view(Shot view, const FaceInstance& face, const FaceSurface& s, SkinShading skin,
                       DecodedPhotos& photos, std::shared_ptr<const PhotoProjection> projection = nullptr);
// The same for a face_view_shot whose face is bound as it is.
Image render_face_view(const Shot& shot, DecodedPhotos& photos);

// [S3.5, Fig. 12] `patches` in the face's place with reflection lines, unlit, rendered in `view`
// (a view_shot, its samples and format the caller's): the inspection's zebra and kao edit's.
Film render_zebra_view(Shot view, const FaceInstance& face, std::vector<BiquarticPatch> patches);
// The same reflection lines on a triangle mesh in the face's place (its vertex normals
// interpolated): the fitted head model's own zebra, to compare the build's with.
Film render_zebra_view(Shot view, PropMesh mesh);

}  // namespace kao
