// The inspection pictures' views (kao build --inspect): the square shot that frames the built head
// from a direction, where it looks, and a rendered film as an image to draw into or tile. Shared
// by the model renders, the zebra, the reference heat maps and the turntable.
#pragma once
#include "face/face_surface.h"
#include "render/film.h"
#include "render/image.h"
#include "scene/shot.h"

namespace kao {

const Vec3f kInspectionBackground(0.18f, 0.18f, 0.18f);

// The feature points' centre: where the head renders look.
Vec3d points_centre(const FaceSurface& s);
// The middle of the face between the cheekbones and the nose tip: where the close views look.
Vec3d face_centre(const FaceSurface& s);

// A square 640 px shot looking at `centre` from direction `dir`, lit from about there, its frame
// `height` times the head's height (vertex to chin).
Shot view_shot(const FaceInstance& face, const FaceSurface& s, const Vec3d& centre, const Vec3d& dir, double height);

// The film's display window over a flat background (scene-linear).
Image film_image(const Film& film, const Vec3f& background = kInspectionBackground);

}  // namespace kao
