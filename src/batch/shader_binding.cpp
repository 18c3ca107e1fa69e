// Shader binding: props get the basic prop material (or the shadow catcher); a face's skin is
// its photos projected back [S4.8] by its photo choice (made here, once per face, from the face
// as photographed), lit or as photographed, its oral cavity dark Lambert, its
// teeth the teeth shader; eyeballs the eye shader; each glTF prop material the prop material with
// its base-colour texture (or the shadow catcher).
#include "batch/shader_binding.h"
#include "shaders/eye.h"
#include "shaders/lambert.h"
#include "shaders/photo_projection.h"
#include "shaders/prop.h"
#include "shaders/shadow_catcher.h"
#include "shaders/skin.h"
#include "shaders/teeth.h"

namespace kao {

namespace {

std::unique_ptr<SurfaceShader> prop_shader(const SurfaceMaterial& m, std::shared_ptr<const PropTexture> base_color = nullptr) {
    if (m.shadow_catcher) return std::make_unique<ShadowCatcherShader>();
    return std::make_unique<PropShader>(to_float(m.albedo), SpecularLobe{float(m.specular), float(m.roughness)},
                                        std::move(base_color));
}
}  // namespace

BoundShaders bind_shaders(const Shot& shot, const ColorConfig& color, DecodedPhotos& photos) {
    BoundShaders b;
    // The world network's patches (build_world_surfaces): the surfaces', then each face's.
    size_t first_patch = 0;
    for (const Surface& s : shot.surfaces) {
        b.owned.push_back(prop_shader(s.material));
        first_patch += s.patches.size();
    }
    b.owned.resize(eye_slot(shot, 0, 0));  // the faces' parts' slots, each filled at its face_slot
    for (size_t k = 0; k < shot.faces.size(); ++k) {
        const FaceInstance& f = shot.faces[k];
        const FacePhotos& ph = f.description().photos;
        ProjectedPhoto front{photos.image(ph.front, color), *photos.silhouette(ph.front, color)};
        ProjectedPhoto side{photos.image(ph.side, color), *photos.silhouette(ph.side, color)};
        const std::shared_ptr<const FaceSurface> photographed = f.photographed();
        std::shared_ptr<const PhotoChoice> choice = f.photo_choice;
        if (!choice)
            choice = std::make_shared<const PhotoChoice>(choose_photos(photographed_skin(*photographed), f.description().params.texture));
        auto photo = std::make_shared<PhotoProjection>(std::move(front), std::move(side), f.reconstruction().mapping, f.transform.inverse(),
                                                       std::move(choice), uint32_t(first_patch));
        first_patch += photographed->patch_count();
        b.owned[face_slot(shot, k, FacePart::Skin)] = std::make_unique<SkinShader>(
            photo, f.skin == SkinShading::Photo ? SkinShader::Mode::Photo : SkinShader::Mode::Lit);
        b.owned[face_slot(shot, k, FacePart::Cavity)] = std::make_unique<LambertShader>(Vec3f(0.05f, 0.012f, 0.012f));
        b.owned[face_slot(shot, k, FacePart::Teeth)] = std::make_unique<TeethShader>();
    }
    for (size_t k = 0; k < 2 * shot.faces.size(); ++k) b.owned.push_back(std::make_unique<EyeShader>());
    for (const Prop& p : shot.props)  // in slot order (prop_slot)
        for (const PropMaterial& m : p.materials) b.owned.push_back(prop_shader(m.surface, m.base_color));
    return b;
}

}  // namespace kao
