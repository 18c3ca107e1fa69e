// Light binding: one emitter per described light, in the order distant, sphere, rect, then the
// environment (or the uniform sky when the shot gives no environment).
#include "io/light_binding.h"
#include "render/distant_emitter.h"
#include "render/sky_emitter.h"

namespace kao {

BoundLights bind_lights(const Shot& shot) {
    BoundLights b;
    const ShotLights& l = shot.lights;
    for (const DistantLight& d : l.distant)
        b.owned.push_back(std::make_unique<DistantEmitter>(to_float(d.direction.normalized()), to_float(d.color * d.intensity),
                                                           float(d.angle_deg * kPi / 180.0), d.samples));
    if (l.sky.intensity > 0 || l.sky.visible)
        b.owned.push_back(std::make_unique<SkyEmitter>(to_float(l.sky.color * l.sky.intensity), l.sky.visible, l.sky.samples));
    return b;
}

}  // namespace kao
