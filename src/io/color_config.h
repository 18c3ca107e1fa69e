// ColorConfig: kao's colour management through OpenColorIO [issue 5]. The config is kao's own
// (scenes/ocio/config.ocio: scene-linear Rec.709 working space, an sRGB texture space, raw data,
// sRGB and Rec.1886 displays with Standard and Filmic views) unless $KAO_OCIO or $OCIO names
// another, or a shot does. Photos are converted to the working space (the `scene_linear` role) by
// their declared colour space; frames are shown through a display and view for previews.
#pragma once
#include "image/image.h"
#include <memory>
#include <string>
#include <vector>

namespace kao {

class ColorConfig {
public:
    // Throws InputError naming the file when the config cannot be read, or `working_space` (the
    // config's scene_linear role when empty) is not one of its spaces.
    explicit ColorConfig(const std::string& path, const std::string& working_space = "");
    // The config of `path` and `working_space`, built once per process and shared: a shot's
    // readers, its binding and its previews use one (configs do not change while kao runs).
    static std::shared_ptr<const ColorConfig> shared(const std::string& path, const std::string& working_space = "");
    // kao's default: $KAO_OCIO, else $OCIO, else ocio/config.ocio in kao's data folder (base/data_paths).
    static const ColorConfig& default_config();
    static std::string default_path();

    const std::string& path() const { return path_; }
    const std::string& working_space() const { return working_; }
    std::vector<std::string> color_spaces() const;
    bool has_color_space(const std::string& name) const;
    // The space textures are painted in: the config's texture_paint role ("" if it has none).
    std::string texture_space() const;

    // `rgb` (interleaved RGB) from `space` into the working space, in place. Throws InputError
    // (naming `where`) for an unknown space.
    void to_working(std::vector<float>& rgb, const std::string& space, const std::string& where) const;
    // Working-space RGB to a display's encoding through one of its views.
    void to_display(std::vector<float>& rgb, const std::string& display, const std::string& view,
                    const std::string& where) const;

private:
    std::string path_, working_;
    std::shared_ptr<const void> config_;  // OCIO::ConstConfigRcPtr, kept out of the header
};

struct Shot;
// The shot's colour config: its own (`color.config`, `color.working_space`) or kao's default;
// the one shared config of those settings (ColorConfig::shared).
std::shared_ptr<const ColorConfig> color_config_of(const Shot& shot);

}  // namespace kao
