// Shader binding: surfaces are Lambert with their albedo; faces are their photos projected back
// [S4.8], the oral cavity dark and the teeth ivory Lambert (skin, eye and teeth shaders: issue 5).
#include "io/shader_binding.h"
#include "io/color_config.h"
#include "io/image_input.h"
#include "shaders/eye.h"
#include "shaders/lambert.h"
#include "shaders/photo_projection.h"

namespace kao {

BoundShaders bind_shaders(const Shot& shot) {
    BoundShaders b;
    const std::shared_ptr<const ColorConfig> color = color_config_of(shot);
    for (const Surface& s : shot.surfaces) b.owned.push_back(std::make_unique<LambertShader>(to_float(s.material.albedo)));
    for (const FaceInstance& f : shot.faces) {
        const FacePhotos& ph = f.description.photos;
        auto front = std::make_shared<Image>(load_image(ph.front.image, ph.front.color_space, *color));
        auto side = std::make_shared<Image>(load_image(ph.side.image, ph.side.color_space, *color));
        // In slot order (face_slot): skin, cavity, teeth.
        b.owned.push_back(std::make_unique<PhotoProjectionShader>(front, side, f.reconstruction.mapping,
                                                                  f.transform.inverse(), f.description.params.photo_blend));
        b.owned.push_back(std::make_unique<LambertShader>(Vec3f(0.05f, 0.012f, 0.012f)));
        b.owned.push_back(std::make_unique<LambertShader>(Vec3f(0.78f, 0.74f, 0.66f)));
    }
    for (size_t k = 0; k < 2 * shot.faces.size(); ++k) b.owned.push_back(std::make_unique<EyeShader>());
    return b;
}

}  // namespace kao
