// ColorConfig: OpenColorIO processors, applied with the CPU path over packed RGB.
#include "io/color_config.h"
#include "base/data_paths.h"
#include "base/error.h"
#include "io/json_document.h"
#include "scene/shot.h"
#include <OpenColorIO/OpenColorIO.h>
#include <algorithm>
#include <cstdlib>
#include <map>
#include <mutex>

namespace OCIO = OCIO_NAMESPACE;

namespace kao {

namespace {

OCIO::ConstConfigRcPtr config_of(const std::shared_ptr<const void>& p) {
    return *static_cast<const OCIO::ConstConfigRcPtr*>(p.get());
}

void apply_processor(const OCIO::ConstProcessorRcPtr& proc, std::vector<float>& rgb) {
    if (rgb.empty()) return;
    OCIO::PackedImageDesc desc(rgb.data(), long(rgb.size() / 3), 1, 3);
    proc->getDefaultCPUProcessor()->apply(desc);
}

}  // namespace

ColorConfig::ColorConfig(const std::string& path, const std::string& working_space) : path_(path) {
    try {
        auto cfg = std::make_shared<OCIO::ConstConfigRcPtr>(OCIO::Config::CreateFromFile(path.c_str()));
        (*cfg)->validate();
        config_ = cfg;
    } catch (const OCIO::Exception& e) {
        throw InputError(path, "", std::string("cannot use the colour config: ") + e.what());
    }
    const OCIO::ConstConfigRcPtr c = config_of(config_);
    const std::string name = working_space.empty() ? OCIO::ROLE_SCENE_LINEAR : working_space;
    const OCIO::ConstColorSpaceRcPtr space = c->getColorSpace(name.c_str());
    if (!space) throw InputError(path, "", "no working space \"" + name + "\" in this config");
    working_ = space->getName();
}

std::string ColorConfig::default_path() {
    for (const char* var : {"KAO_OCIO", "OCIO"})
        if (const char* v = std::getenv(var); v && *v) return v;
    return data_path("ocio/config.ocio");
}

std::shared_ptr<const ColorConfig> ColorConfig::shared(const std::string& path, const std::string& working_space) {
    static std::mutex mutex;
    static std::map<std::pair<std::string, std::string>, std::shared_ptr<const ColorConfig>> built;
    const std::lock_guard<std::mutex> lock(mutex);
    std::shared_ptr<const ColorConfig>& config = built[{path, working_space}];
    if (!config) config = std::make_shared<const ColorConfig>(path, working_space);  // a throw leaves it empty
    return config;
}

const ColorConfig& ColorConfig::default_config() {
    static const std::shared_ptr<const ColorConfig> config = shared(default_path());
    return *config;
}

std::vector<std::string> ColorConfig::color_spaces() const {
    const OCIO::ConstConfigRcPtr c = config_of(config_);
    std::vector<std::string> out;
    for (int i = 0; i < c->getNumColorSpaces(); ++i) out.push_back(c->getColorSpaceNameByIndex(i));
    return out;
}

bool ColorConfig::has_color_space(const std::string& name) const {
    return config_of(config_)->getColorSpace(name.c_str()) != nullptr;
}

std::string ColorConfig::texture_space() const {
    const OCIO::ConstConfigRcPtr c = config_of(config_);
    if (!c->hasRole(OCIO::ROLE_TEXTURE_PAINT)) return "";
    const OCIO::ConstColorSpaceRcPtr space = c->getColorSpace(OCIO::ROLE_TEXTURE_PAINT);
    return space ? space->getName() : "";
}

void ColorConfig::to_working(std::vector<float>& rgb, const std::string& space, const std::string& where) const {
    if (!has_color_space(space)) {
        throw InputError(where, "", "unknown colour space \"" + space + "\" in " + path_ + " (it has " +
                                        quoted_list(color_spaces()) + ")");
    }
    const OCIO::ConstConfigRcPtr c = config_of(config_);
    apply_processor(c->getProcessor(space.c_str(), working_.c_str()), rgb);
}

void ColorConfig::to_display(std::vector<float>& rgb, const std::string& display, const std::string& view,
                             const std::string& where) const {
    const OCIO::ConstConfigRcPtr c = config_of(config_);
    std::vector<std::string> displays, views;
    for (int i = 0; i < c->getNumDisplays(); ++i) displays.push_back(c->getDisplay(i));
    if (std::find(displays.begin(), displays.end(), display) == displays.end())
        throw InputError(where, "", "unknown display \"" + display + "\" in " + path_ + " (it has " + quoted_list(displays) + ")");
    for (int i = 0; i < c->getNumViews(display.c_str()); ++i) views.push_back(c->getView(display.c_str(), i));
    if (std::find(views.begin(), views.end(), view) == views.end())
        throw InputError(where, "", "display \"" + display + "\" has no view \"" + view + "\" (it has " + quoted_list(views) + ")");
    try {
        apply_processor(c->getProcessor(working_.c_str(), display.c_str(), view.c_str(), OCIO::TRANSFORM_DIR_FORWARD), rgb);
    } catch (const OCIO::Exception& e) {
        throw InputError(where, "", "display \"" + display + "\", view \"" + view + "\": " + e.what());
    }
}

std::shared_ptr<const ColorConfig> color_config_of(const Shot& shot) {
    return ColorConfig::shared(shot.color.config.empty() ? ColorConfig::default_path() : shot.color.config,
                               shot.color.working_space);
}

}  // namespace kao
