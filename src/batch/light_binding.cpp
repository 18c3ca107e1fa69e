// Light binding: one emitter per described light, in the order distant, sphere, rect, then the
// environment (or the uniform sky when the shot gives no environment). An environment's image
// is read through OpenImageIO and converted to the working space by the shot's colour config.
#include "batch/light_binding.h"
#include "io/image_input.h"
#include "render/distant_emitter.h"
#include "render/environment_emitter.h"
#include "render/rect_emitter.h"
#include "render/sky_emitter.h"
#include "render/sphere_emitter.h"

namespace kao {

namespace {

std::unique_ptr<Emitter> environment_emitter(const EnvironmentLight& e, const ColorConfig& color) {
    const std::string space = e.color_space.empty() ? color.working_space() : e.color_space;
    return std::make_unique<EnvironmentEmitter>(load_image(e.image, space, color), float(e.intensity),
                                                float(radians(e.rotation_deg)), e.visible, e.samples);
}
}  // namespace

BoundLights bind_lights(const Shot& shot, const ColorConfig& color) {
    BoundLights b;
    const ShotLights& l = shot.lights;
    for (const DistantLight& d : l.distant)
        b.owned.push_back(std::make_unique<DistantEmitter>(to_float(d.direction.normalized()), to_float(d.color * d.intensity),
                                                           float(radians(d.angle_deg)), d.samples));
    for (const SphereLight& s : l.spheres)
        b.owned.push_back(std::make_unique<SphereEmitter>(to_float(s.position), float(s.radius),
                                                          to_float(s.color * s.intensity), s.samples));
    for (const RectLight& r : l.rects)
        b.owned.push_back(std::make_unique<RectEmitter>(to_float(r.center), to_float(r.edge_u), to_float(r.edge_v),
                                                        to_float(r.color * r.intensity), r.samples));
    if (l.environment) {
        b.owned.push_back(environment_emitter(*l.environment, color));
    } else if (l.sky.intensity > 0 || l.sky.visible) {
        b.owned.push_back(std::make_unique<SkyEmitter>(to_float(l.sky.color * l.sky.intensity), l.sky.visible, l.sky.samples));
    }
    return b;
}

}  // namespace kao
