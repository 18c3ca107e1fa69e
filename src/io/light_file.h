// Light reading: the shot file's lights, from its "lights" array (distant, sphere, rect and
// environment lights, each {"type": ..., fields of scene/lights.h}) or its older keys "light"
// (one distant light) and "sky" (the uniform sky), checked with JSON pointers like the rest of
// the shot file.
#pragma once
#include "io/json_document.h"
#include "scene/shot.h"

namespace kao {

// The lights of the shot file whose root object is `root`. `shot` gives the file's path (image
// paths are relative to its folder) and its colour settings (environment colour spaces are
// checked against them), so its "color" must be read first.
// - "lights" replaces the default key light; "light" may then not be given as well.
// - Without "lights", "light" (or the default key light) is the one distant light.
// - The uniform sky ("sky", or its default) lights the shot unless an environment is given; an
//   environment with "sky" as well is a mistake.
ShotLights read_shot_lights(const JsonField& root, const Shot& shot);

}  // namespace kao
