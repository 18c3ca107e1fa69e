// DecodedPhotos: one run's face photos, each decoded once (OpenImageIO, then OpenColorIO into a
// config's working space) and its silhouette [S4.2] made once from that decode. The head fit's
// outline, the skin's photo projection [S4.8] and the inspection's overlays of one command read
// the same images instead of decoding the file again (kao build --inspect used to decode the demo
// face's front photo 15 times and its side photo 14). A photo is known by its file, its colour space and the config (file and
// working space) it is converted with.
#pragma once
#include "face/face_photos.h"
#include "face/outline.h"
#include "io/color_config.h"
#include "image/image.h"
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>

namespace kao {

class DecodedPhotos {
public:
    // Throws InputError naming the file when it cannot be read.
    std::shared_ptr<const Image> image(const FacePhoto& photo, const ColorConfig& color = ColorConfig::default_config());
    std::shared_ptr<const PhotoSilhouette> silhouette(const FacePhoto& photo,
                                                      const ColorConfig& color = ColorConfig::default_config());

private:
    struct Decoded {
        std::shared_ptr<const Image> image;
        std::shared_ptr<const PhotoSilhouette> silhouette;  // made on first request
    };
    Decoded& decoded(const FacePhoto& photo, const ColorConfig& color);  // with mutex_ held

    std::mutex mutex_;
    std::map<std::tuple<std::string, std::string, std::string, std::string>, Decoded> photos_;
};

}  // namespace kao
