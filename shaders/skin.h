// Skin: the face's skin, coloured by its projected photographs [S4.8].
//   photo mode: the photo as it is, unlit (the paper's look: its figures are the photographs
//     mapped back onto the surface); the shot's lights do not touch it.
//   lit mode (the default): the photo is the albedo under the shot's lights. Diffuse with a
//     coloured wrap (light reaches a little past the terminator, further in red than in blue,
//     the cheap look of light scattered under the skin) plus a rough dielectric specular lobe.
// The photos carry the lighting of the day they were taken (soft highlights, shading in the
// folds); lit mode lights that again, so the baked shading darkens the same places twice. Flat,
// even photographs give the best lit faces; that is the face file's business, not the shader's.
#pragma once
#include "render/shader.h"
#include "shaders/microfacet.h"
#include "shaders/photo_projection.h"
#include <memory>

namespace kao {

struct SkinLook {
    Vec3f wrap{0.30f, 0.14f, 0.10f};  // per channel: how far past the terminator (in cosine) light reaches
    SpecularLobe specular{0.028f, 0.55f};  // skin's IOR 1.4; a broad, oily sheen
};

class SkinShader : public GlossyShader {
public:
    enum class Mode { Lit, Photo };
    SkinShader(std::shared_ptr<const PhotoProjection> photo, Mode mode, const SkinLook& look = {});
    Vec3f scatter(const ShadingPoint& sp, const Vec3f& wi, const Vec3f& wo) const override;
    Vec3f albedo(const ShadingPoint& sp) const override { return photo_at(sp); }
    Vec3f emission(const ShadingPoint& sp, const Vec3f& wo) const override;
    void look_up(ShadingPoint& sp) const override { sp.texture = photo_->color(sp); }

private:
    Vec3f photo_at(const ShadingPoint& sp) const { return sp.texture ? *sp.texture : photo_->color(sp); }

    std::shared_ptr<const PhotoProjection> photo_;
    Mode mode_;
    SkinLook look_;
};

}  // namespace kao
