// Skin: wrap diffuse (c + w) / (1 + w) per channel, scaled by what the specular lobe does not
// reflect toward the viewer, plus the lobe; or, in photo mode, the photo as emission.
#include "shaders/skin.h"
#include <algorithm>

namespace kao {

SkinShader::SkinShader(std::shared_ptr<const PhotoProjection> photo, Mode mode, const SkinLook& look)
    : GlossyShader({look.specular, mode == Mode::Lit ? 0.3f : 0.0f}), photo_(std::move(photo)), mode_(mode), look_(look) {}

Vec3f SkinShader::scatter(const ShadingPoint& sp, const Vec3f& wi, const Vec3f& wo) const {
    if (mode_ == Mode::Photo) return Vec3f(0.0f);
    const float c = sp.n.dot(wi);
    auto wrap = [c](float w) { return std::max(0.0f, (c + w) / (1.0f + w)); };
    const Vec3f diffuse_cos(wrap(look_.wrap.x), wrap(look_.wrap.y), wrap(look_.wrap.z));
    // What the sheen does not reflect toward the viewer enters the skin (at the view's angle: the
    // light's may be past the terminator, where the wrap still brings some).
    const float transmitted = 1.0f - look_.specular.fresnel(sp.n.dot(wo));
    const Vec3f a = photo_at(sp);
    const Vec3f diffuse = a * diffuse_cos;
    return diffuse * (transmitted / float(kPi)) + Vec3f(look_.specular.scatter(sp.n, wi, wo));
}

Vec3f SkinShader::emission(const ShadingPoint& sp, const Vec3f&) const {
    return mode_ == Mode::Photo ? photo_at(sp) : Vec3f(0.0f);
}

}  // namespace kao
