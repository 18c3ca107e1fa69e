// Photo projection [S4.8]: the face's skin coloured by its front and side photographs projected
// back in parallel, each point blended between the two by its normal (the front photo where the
// surface faces forward, the side photo toward the sides and the back; the side photo serves both
// sides, as the paper's one side photo does), or from one photo only, as the face file chooses.
// The point is the hit's reference position (Pref: the skin as photographed), so the texture stays
// on the skin when lids, lips or expressions move it. It is a texture, not a shader: the skin
// shader (shaders/skin) shows it as it is or uses it as its albedo. The photos' own baked
// lighting stays in the colour either way.
#pragma once
#include "face/face_parameters.h"
#include "face/photo_reconstruction.h"
#include "render/image.h"
#include "render/shader.h"
#include <memory>

namespace kao {

class PhotoProjection {
public:
    PhotoProjection(std::shared_ptr<const Image> front, std::shared_ptr<const Image> side, PhotoMapping mapping,
                    const Mat4d& world_to_face, PhotoBlend blend = PhotoBlend::Normal);
    // The photos' colour at the hit's reference point (scene-linear).
    Vec3f color(const ShadingPoint& sp) const;

private:
    std::shared_ptr<const Image> front_, side_;
    PhotoMapping mapping_;
    Mat4d world_to_face_;
    PhotoBlend blend_;
};

}  // namespace kao
