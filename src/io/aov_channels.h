// The AOVs as a compositor sees them: for each one, its name in the shot file (which is also its
// EXR layer), its EXR channels, its flag in AovSelection and its buffer in the Film. The shot file
// reads the names from here and the EXR writer the channels, so the two cannot drift apart.
#pragma once
#include "image/film.h"
#include "scene/shot.h"
#include <string>
#include <utility>
#include <vector>

namespace kao {

struct AovChannels {
    const char* name;                   // as the shot file's "aovs" lists it: "N", "P", "motion", ...
    bool AovSelection::*selected;       // its flag in the shot's selection
    std::vector<float> Film::*buffer;   // the film's buffer: channels() values per pixel
    std::vector<const char*> channels;  // EXR channel names, OpenEXR's layer.channel convention

    size_t per_pixel() const { return channels.size(); }
};

// Every AOV kao writes, in the order the docs list them (Z first).
const std::vector<AovChannels>& aov_channels();
// The names the shot file accepts, for messages listing the choices.
std::vector<std::string> aov_names();

// The partId values (FramePart) and their names: 0 none, 1 skin, 2 eye, 3 teeth, 4 cavity, 5 prop.
const std::vector<std::pair<int, std::string>>& part_ids();
// The same as a text a tool can split: "0=none,1=skin,2=eye,3=teeth,4=cavity,5=prop".
std::string part_id_legend();

}  // namespace kao
