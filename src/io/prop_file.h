// Props in shot files: glTF 2.0 meshes (.glb or .gltf) placed in the world, each primitive with
// its material mapped onto kao's prop material, and the base-colour texture decoded into the
// working space. Every problem, in the shot or in the glTF, is one InputError naming the shot
// file and the prop's JSON pointer, and in its message the glTF file and the place in it.
//
//   "props": [{"gltf": "set.glb",                       relative to the shot file's folder
//              "transform": {...},                      as a surface's; applied after the glTF's
//                                                       node hierarchy (the glTF scene is placed)
//              "material": {"albedo", "specular", "roughness", "shadow_catcher"},   overrides
//              "color_space": "sRGB - Texture"}]        the base-colour texture's; default the
//                                                       config's texture_paint role
//
// The material mapping (kao's prop material is a diffuse albedo under one untinted dielectric
// GGX lobe, so metals are approximated):
//   albedo    = baseColorFactor.rgb * baseColorTexture.rgb * (1 - metallic)
//   specular  = 0.04 * (1 - metallic) + luminance(baseColorFactor.rgb) * metallic   (f0)
//   roughness = roughnessFactor (glTF's perceptual roughness: GGX alpha = roughness^2, as kao's)
// A primitive without a material gets kao's default prop material (0.6 grey Lambert). The
// overrides replace the mapped values: `albedo` the whole base colour (factor and texture),
// `specular` f0, `roughness`, `shadow_catcher` every material of the prop. Not read: alpha
// (props are opaque), metallicRoughness, normal, occlusion and emissive textures, KHR_materials_*
// extensions, KHR_texture_transform. Colour factors are taken as working-space values, as every
// colour in a shot file.
#pragma once
#include "scene/shot.h"
#include <vector>

namespace kao {

class JsonField;

// The shot's `props` array; `shot` gives the shot file's path and its colour settings.
std::vector<Prop> read_props(const JsonField& f, const Shot& shot);

}  // namespace kao
