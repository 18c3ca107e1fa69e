// The AOV table: shot-file names, EXR channels (docs/ARCHITECTURE.md, "The EXR frame"), the
// selection flags and film buffers they come from.
#include "io/aov_channels.h"

namespace kao {

const std::vector<AovChannels>& aov_channels() {
    static const std::vector<AovChannels> table{
        {"Z", &AovSelection::z, &Film::depth, {"Z"}},
        {"N", &AovSelection::normal, &Film::normal, {"N.X", "N.Y", "N.Z"}},
        {"P", &AovSelection::position, &Film::position, {"P.X", "P.Y", "P.Z"}},
        {"motion", &AovSelection::motion, &Film::motion, {"motion.X", "motion.Y"}},
        {"albedo", &AovSelection::albedo, &Film::albedo, {"albedo.R", "albedo.G", "albedo.B"}},
        {"partId", &AovSelection::part, &Film::part, {"partId"}},
        {"shadow", &AovSelection::shadow, &Film::shadow, {"shadow"}},
    };
    return table;
}

std::vector<std::string> aov_names() {
    std::vector<std::string> names;
    for (const AovChannels& a : aov_channels()) names.emplace_back(a.name);
    return names;
}

const std::vector<std::pair<int, std::string>>& part_ids() {
    static const std::vector<std::pair<int, std::string>> ids{
        {int(FramePart::None), "none"},   {int(FramePart::Skin), "skin"},     {int(FramePart::Eye), "eye"},
        {int(FramePart::Teeth), "teeth"}, {int(FramePart::Cavity), "cavity"}, {int(FramePart::Prop), "prop"},
    };
    return ids;
}

std::string part_id_legend() {
    std::string legend;
    for (const auto& [id, name] : part_ids()) legend += (legend.empty() ? "" : ",") + std::to_string(id) + "=" + name;
    return legend;
}

}  // namespace kao
