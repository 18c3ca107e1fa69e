// Prop: the basic material of a shot's props (a floor, a table, a set piece): a diffuse albedo
// under a rough dielectric specular lobe; specular 0 is plain Lambert. A glTF prop's base-colour
// texture, looked up at the hit's TEXCOORD_0 (ShadingPoint::uw), multiplies the albedo.
#pragma once
#include "render/shader.h"
#include "scene/prop_texture.h"
#include "shaders/microfacet.h"
#include <memory>

namespace kao {

// The texture's colour at glTF texture coordinates `uv` ((0, 0) the image's top-left corner, v
// down), through its wrap modes, nearest or bilinear between texel centres.
Vec3f texture_color(const PropTexture& texture, const Vec2f& uv);

class PropShader : public GlossyShader {
public:
    PropShader(const Vec3f& albedo, const SpecularLobe& specular, std::shared_ptr<const PropTexture> base_color = nullptr)
        : GlossyShader({specular, specular.f0 > 0.0f ? 0.3f : 0.0f}), albedo_(albedo), specular_(specular),
          base_color_(std::move(base_color)) {}
    Vec3f scatter(const ShadingPoint& sp, const Vec3f& wi, const Vec3f& wo) const override;
    Vec3f albedo(const ShadingPoint& sp) const override { return base_color_at(sp); }
    void look_up(ShadingPoint& sp) const override {
        if (base_color_) sp.texture = base_color_at(sp);
    }

private:
    Vec3f base_color_at(const ShadingPoint& sp) const {
        if (!base_color_) return albedo_;
        if (sp.texture) return *sp.texture;
        const Vec3f t = texture_color(*base_color_, sp.uw);
        return albedo_ * t;
    }

    Vec3f albedo_;
    SpecularLobe specular_;
    std::shared_ptr<const PropTexture> base_color_;
};

}  // namespace kao
