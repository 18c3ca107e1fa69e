// DecodedPhotos: a map from (file, colour space, config, working space) to the decoded photo.
#include "io/decoded_photos.h"
#include "io/image_input.h"
#include "io/photo_silhouette.h"

namespace kao {

DecodedPhotos::Decoded& DecodedPhotos::decoded(const FacePhoto& photo, const ColorConfig& color) {
    Decoded& d = photos_[{photo.image, photo.color_space, color.path(), color.working_space()}];
    if (!d.image) d.image = std::make_shared<const Image>(load_image(photo.image, photo.color_space, color));
    return d;
}

std::shared_ptr<const Image> DecodedPhotos::image(const FacePhoto& photo, const ColorConfig& color) {
    const std::lock_guard<std::mutex> lock(mutex_);
    return decoded(photo, color).image;
}

std::shared_ptr<const PhotoSilhouette> DecodedPhotos::silhouette(const FacePhoto& photo, const ColorConfig& color) {
    const std::lock_guard<std::mutex> lock(mutex_);
    Decoded& d = decoded(photo, color);
    if (!d.silhouette) d.silhouette = std::make_shared<const PhotoSilhouette>(photo_silhouette(*d.image));
    return d.silhouette;
}

}  // namespace kao
