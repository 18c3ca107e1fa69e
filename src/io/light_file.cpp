// Light reading: one function per light type; the "lights" array dispatches on "type".
#include "io/light_file.h"
#include "io/color_config.h"
#include "io/image_input.h"
#include <filesystem>
#include <string>
#include <vector>

namespace kao {

namespace {

const std::vector<std::string> kLightTypes = {"distant", "sphere", "rect", "environment"};

int read_samples(const JsonField& f) { return int(f.integer_in(1, 1024, "a shadow-ray count from 1 to 1024")); }

Vec3d read_point(const JsonField& f) { return f.vec3("a point [x, y, z]"); }

// A direction or an edge: three numbers, not all zero.
Vec3d read_nonzero(const JsonField& f, const std::string& expectation) {
    const Vec3d v = f.vec3(expectation);
    if (v.length() == 0) f.expected(expectation);
    return v;
}

// The distant light's fields (its keys are checked by the caller: the array's entries also have
// "type").
DistantLight distant_fields(const JsonField& f) {
    DistantLight light;
    if (f.has("direction"))
        light.direction = read_nonzero(f.at("direction"), "a non-zero direction [x, y, z] toward the light").normalized();
    if (f.has("color")) light.color = f.at("color").color();
    if (f.has("intensity")) light.intensity = f.at("intensity").non_negative_number();
    if (f.has("angle_deg"))
        light.angle_deg = f.at("angle_deg").number_in(0.0, 90.0, "an angular diameter from 0 to 90 degrees");
    if (f.has("samples")) light.samples = read_samples(f.at("samples"));
    return light;
}

DistantLight read_legacy_light(const JsonField& f) {
    f.expect_object({"direction", "color", "intensity", "angle_deg", "samples"},
                    "a light object {direction, color, intensity, angle_deg, samples}");
    return distant_fields(f);
}

Sky read_sky(const JsonField& f) {
    f.expect_object({"color", "intensity", "visible", "samples"}, "a sky object {color, intensity, visible, samples}");
    Sky sky;
    if (f.has("color")) sky.color = f.at("color").color();
    if (f.has("intensity")) sky.intensity = f.at("intensity").non_negative_number();
    if (f.has("visible")) sky.visible = f.at("visible").boolean("true or false");
    if (f.has("samples")) sky.samples = read_samples(f.at("samples"));
    return sky;
}

SphereLight read_sphere(const JsonField& f) {
    f.expect_object({"type", "position", "radius", "color", "intensity", "samples"},
                    "a sphere light {type, position, radius, color, intensity, samples}");
    SphereLight light;
    light.position = read_point(f.required("position", "the sphere's centre [x, y, z]"));
    if (f.has("radius")) light.radius = f.at("radius").positive_number();
    if (f.has("color")) light.color = f.at("color").color();
    if (f.has("intensity")) light.intensity = f.at("intensity").non_negative_number();
    if (f.has("samples")) light.samples = read_samples(f.at("samples"));
    return light;
}

RectLight read_rect(const JsonField& f) {
    f.expect_object({"type", "center", "edge_u", "edge_v", "color", "intensity", "samples"},
                    "a rect light {type, center, edge_u, edge_v, color, intensity, samples}");
    RectLight light;
    const std::string edge = "a non-zero edge vector [x, y, z]";
    light.center = read_point(f.required("center", "the rectangle's centre [x, y, z]"));
    light.edge_u = read_nonzero(f.required("edge_u", edge), edge);
    const JsonField v = f.required("edge_v", edge);
    light.edge_v = read_nonzero(v, edge);
    if (light.edge_u.cross(light.edge_v).length() <= 1e-9 * light.edge_u.length() * light.edge_v.length())
        v.expected("an edge vector not parallel to edge_u (the light emits along edge_u x edge_v)");
    if (f.has("color")) light.color = f.at("color").color();
    if (f.has("intensity")) light.intensity = f.at("intensity").non_negative_number();
    if (f.has("samples")) light.samples = read_samples(f.at("samples"));
    return light;
}

// An image path relative to the shot file's folder; the file must exist and open as an image.
std::string read_image_path(const JsonField& f, const std::string& shot_path) {
    const std::string expectation = "an image file path (a lat-long EXR or HDR)";
    const std::string text = f.string(expectation);
    if (text.empty()) f.expected(expectation);
    const std::filesystem::path rel(text);
    const std::filesystem::path path =
        (rel.is_absolute() ? rel : std::filesystem::path(shot_path).parent_path() / rel).lexically_normal();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) f.fail("no such image file: " + path.string());
    const std::string problem = image_open_error(path.string());
    if (!problem.empty()) f.fail("cannot read the image " + path.string() + ": " + problem);
    return path.string();
}

EnvironmentLight read_environment(const JsonField& f, const Shot& shot) {
    f.expect_object({"type", "image", "color_space", "intensity", "rotation_deg", "visible", "samples"},
                    "an environment light {type, image, color_space, intensity, rotation_deg, visible, samples}");
    EnvironmentLight light;
    light.image = read_image_path(f.required("image", "the lat-long image's path"), shot.path);
    if (f.has("color_space")) {
        const JsonField c = f.at("color_space");
        light.color_space = c.string("a colour space of the shot's OCIO config");
        const std::shared_ptr<const ColorConfig> color = color_config_of(shot);
        if (!color->has_color_space(light.color_space))
            c.fail("no colour space \"" + light.color_space + "\" in " + color->path() + " (it has " +
                   quoted_list(color->color_spaces()) + ")");
    }
    if (f.has("intensity")) light.intensity = f.at("intensity").non_negative_number();
    if (f.has("rotation_deg")) light.rotation_deg = f.at("rotation_deg").number("an angle about +Y in degrees");
    if (f.has("visible")) light.visible = f.at("visible").boolean("true or false");
    if (f.has("samples")) light.samples = read_samples(f.at("samples"));
    return light;
}

// The light type of an entry of "lights": one of kLightTypes.
std::string read_type(const JsonField& entry) {
    if (!entry.value().is_object())
        entry.expected("a light object {type, ...} with type " + quoted_list(kLightTypes));
    const JsonField t = entry.required("type", "the light's type: " + quoted_list(kLightTypes));
    const std::string type = t.string("a light type: " + quoted_list(kLightTypes));
    for (const std::string& known : kLightTypes)
        if (type == known) return type;
    const std::string close = closest_name(type, kLightTypes);
    t.fail("unknown light type \"" + type + "\"" + (close.empty() ? "" : " (did you mean \"" + close + "\"?)") +
           "; the types are " + quoted_list(kLightTypes));
}

// The "lights" array; `environment_at` gets the pointer of its environment light, if any.
void read_lights_array(const JsonField& f, const Shot& shot, ShotLights& lights, std::string& environment_at) {
    f.expect_array("an array of lights {type, ...}");
    for (size_t i = 0; i < f.value().size(); ++i) {
        const JsonField e = f.at(i);
        const std::string type = read_type(e);
        if (type == "distant") {
            e.expect_object({"type", "direction", "color", "intensity", "angle_deg", "samples"},
                            "a distant light {type, direction, color, intensity, angle_deg, samples}");
            lights.distant.push_back(distant_fields(e));
        } else if (type == "sphere") {
            lights.spheres.push_back(read_sphere(e));
        } else if (type == "rect") {
            lights.rects.push_back(read_rect(e));
        } else {
            if (lights.environment)
                e.fail("expected at most one environment light (" + environment_at + " is one already)");
            lights.environment = read_environment(e, shot);
            environment_at = e.pointer();
        }
    }
}

}  // namespace

ShotLights read_shot_lights(const JsonField& root, const Shot& shot) {
    ShotLights lights;
    std::string environment_at;
    if (root.has("lights")) {
        if (root.has("light"))
            root.at("light").fail(
                "expected either \"light\" or \"lights\", not both (give the distant light in \"lights\" as "
                "{\"type\": \"distant\", ...})");
        read_lights_array(root.at("lights"), shot, lights, environment_at);
    } else {
        // One key light unless the shot says otherwise.
        lights.distant = {root.has("light") ? read_legacy_light(root.at("light")) : DistantLight{}};
    }
    if (root.has("sky")) {
        if (lights.environment)
            root.at("sky").fail("expected no \"sky\" with an environment light (" + environment_at +
                                " replaces the uniform sky)");
        lights.sky = read_sky(root.at("sky"));
    }
    return lights;
}

}  // namespace kao
