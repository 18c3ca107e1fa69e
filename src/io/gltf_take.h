// glTF capture takes: an animation of morph-target weights whose mesh names its targets with
// ARKit names (`extras.targetNames`, as Blender, three.js and kao's own export write them:
// "jawOpen", or kao's expression name "arkit/jawOpen"), read into a CaptureTake. Its times are
// seconds from the shot's first frame (CaptureTake::Clock::ShotStart); the curves the mesh does
// not name are not in the take (has_curve false); there are no head or eye turns.
#pragma once
#include "scene/capture_take.h"
#include <string>

namespace kao {

// The animation to read: by index, or by name (`by_name`); `given` false: the file's only one.
struct GltfTakeChoice {
    bool given = false;
    bool by_name = false;
    int index = 0;
    std::string name;
};

// Reads the first channel of the chosen animation that animates a mesh's `weights` (LINEAR
// sampler). Throws InputError(path, JSON pointer, what) for no such animation or channel, a
// node without a mesh, a mesh without targetNames, a name that is not ARKit's (with the nearest
// one), a STEP or CUBICSPLINE sampler, times that do not increase, too few output values.
CaptureTake load_gltf_take(const std::string& path, const GltfTakeChoice& choice);

}  // namespace kao
