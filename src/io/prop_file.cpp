// Props in shot files: the prop entry read and checked, its glTF loaded (placed by the entry's
// transform), each glTF material mapped onto kao's prop material and its texture decoded.
#include "io/prop_file.h"
#include "base/error.h"
#include "io/color_config.h"
#include "io/gltf_mesh.h"
#include "io/image_input.h"
#include "io/json_document.h"
#include "io/shot_transform.h"
#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <tuple>

namespace kao {

namespace {

// The shot's material keys for a prop: each replaces what the glTF's material maps to.
struct MaterialOverride {
    std::optional<Vec3d> albedo;
    std::optional<double> specular, roughness;
    std::optional<bool> shadow_catcher;
};

MaterialOverride read_override(const JsonField& f) {
    f.expect_object({"albedo", "specular", "roughness", "shadow_catcher"},
                    "a material override {albedo, specular, roughness, shadow_catcher}");
    MaterialOverride o;
    if (f.has("albedo")) o.albedo = f.at("albedo").unit_color();
    if (f.has("specular"))
        o.specular = f.at("specular").number_in(0.0, 1.0, "a reflectance from 0 to 1 (0.04 for most props)");
    if (f.has("roughness")) o.roughness = f.at("roughness").number_in(0.0, 1.0, "a roughness from 0 (mirror) to 1");
    if (f.has("shadow_catcher")) o.shadow_catcher = f.at("shadow_catcher").boolean("true or false");
    return o;
}

// The glTF material's metallic-roughness factors on kao's prop material (prop_file.h).
SurfaceMaterial mapped_material(const GltfMaterial& g) {
    SurfaceMaterial m;  // kao's default, for primitives without a material
    if (g.index < 0) return m;
    const auto unit = [](double v) { return std::clamp(v, 0.0, 1.0); };
    const Vec3d base(unit(g.base_color_factor[0]), unit(g.base_color_factor[1]), unit(g.base_color_factor[2]));
    const double metal = unit(g.metallic);
    m.albedo = base * (1.0 - metal);
    m.specular = 0.04 * (1.0 - metal) + (0.2126 * base.x + 0.7152 * base.y + 0.0722 * base.z) * metal;
    m.roughness = unit(g.roughness);
    return m;
}

TextureWrap wrap_of(int gl) {
    if (gl == kGltfClampToEdge) return TextureWrap::ClampToEdge;
    if (gl == kGltfMirroredRepeat) return TextureWrap::MirroredRepeat;
    return TextureWrap::Repeat;
}

// One prop entry's textures, each image and sampler decoded once however many materials use it.
class TextureDecoder {
public:
    TextureDecoder(const std::string& gltf, const std::string& color_space, const ColorConfig& color)
        : gltf_(gltf), space_(color_space), color_(color) {}

    std::shared_ptr<const PropTexture> decode(const GltfTexture& t) {
        const auto key = std::make_tuple(t.image.where, t.wrap_s, t.wrap_t, t.mag_filter);
        if (const auto it = done_.find(key); it != done_.end()) return it->second;
        // An external image's errors name its file; an embedded one's the glTF and the image.
        const bool external = !t.image.file.empty();
        Image img = load_image_from_memory(*t.image.bytes, t.image.mime_type.empty() ? t.image.file : t.image.mime_type,
                                           space_, color_, external ? t.image.file : gltf_,
                                           external ? "" : t.image.where);
        auto out = std::make_shared<PropTexture>();
        out->width = img.width;
        out->height = img.height;
        out->rgb = std::move(img.rgb);
        out->wrap_u = wrap_of(t.wrap_s);
        out->wrap_v = wrap_of(t.wrap_t);
        out->nearest = t.mag_filter == kGltfNearest;
        return done_[key] = out;
    }

private:
    const std::string& gltf_;
    std::string space_;
    const ColorConfig& color_;
    std::map<std::tuple<std::string, int, int, int>, std::shared_ptr<const PropTexture>> done_;
};

// The base-colour texture's colour space: the entry's, else the config's texture space.
std::string texture_space(const JsonField& e, const ColorConfig& color) {
    if (!e.has("color_space")) return color.texture_space();
    const JsonField c = e.at("color_space");
    const std::string space = c.string("a colour space of the shot's OCIO config");
    if (!color.has_color_space(space))
        c.fail("no colour space \"" + space + "\" in " + color.path() + " (it has " + quoted_list(color.color_spaces()) + ")");
    return space;
}

Prop read_prop(const JsonField& e, const Shot& shot, const ColorConfig& color) {
    e.expect_object({"gltf", "transform", "material", "color_space"}, "a prop {gltf, transform, material, color_space}");
    const JsonField file = e.required("gltf", "the glTF file (.glb or .gltf)");
    const std::filesystem::path rel = file.string("a glTF file path (.glb or .gltf)");
    if (rel.empty()) file.expected("a glTF file path (.glb or .gltf)");
    Prop prop;
    prop.file = (rel.is_absolute() ? rel : std::filesystem::path(shot.path).parent_path() / rel).lexically_normal().string();
    GltfOptions options;
    options.materials = true;
    if (e.has("transform")) options.placement = read_shot_transform(e.at("transform"));
    const MaterialOverride override = e.has("material") ? read_override(e.at("material")) : MaterialOverride{};
    const std::string space = texture_space(e, color);
    try {
        TexturedMesh mesh = load_gltf_mesh(prop.file, options);
        TextureDecoder textures(prop.file, space, color);
        for (const GltfMaterial& g : mesh.materials) {
            PropMaterial m;
            m.name = g.name;
            m.surface = mapped_material(g);
            if (override.albedo) {
                m.surface.albedo = *override.albedo;  // the whole base colour: no texture
            } else if (g.base_color_texture) {
                if (space.empty())
                    e.fail("the colour config " + color.path() +
                           " has no texture_paint role: give \"color_space\" for the base-colour textures");
                m.base_color = textures.decode(*g.base_color_texture);
            }
            if (override.specular) m.surface.specular = *override.specular;
            if (override.roughness) m.surface.roughness = *override.roughness;
            if (override.shadow_catcher) m.surface.shadow_catcher = *override.shadow_catcher;
            prop.materials.push_back(std::move(m));
        }
        prop.mesh.positions = std::move(mesh.positions);
        prop.mesh.normals = std::move(mesh.normals);
        prop.mesh.texcoords = std::move(mesh.texcoords);
        prop.mesh.indices = std::move(mesh.indices);
        prop.mesh.triangle_material = std::move(mesh.triangle_material);
    } catch (const InputError& err) {
        if (err.file() == shot.path) throw;  // already at the prop's pointer
        file.fail(err.what());
    }
    return prop;
}

}  // namespace

std::vector<Prop> read_props(const JsonField& f, const Shot& shot) {
    const std::string expectation = "an array of props {gltf, transform, material, color_space}";
    f.expect_array(expectation);
    const std::shared_ptr<const ColorConfig> color = color_config_of(shot);
    std::vector<Prop> props;
    for (size_t i = 0; i < f.value().size(); ++i) props.push_back(read_prop(f.at(i), shot, *color));
    return props;
}

}  // namespace kao
