// Photo silhouettes: background from the four corners, then a scan of every row.
#include "io/photo_silhouette.h"
#include "io/image_input.h"
#include <algorithm>
#include <cmath>

namespace kao {

PhotoSilhouette photo_silhouette(const Image& img, float threshold) {
    Vec3f bg(0.0f);
    int n = 0;
    const int k = std::max(1, std::min(img.width, img.height) / 64);
    for (int cy : {0, img.height - k})
        for (int cx : {0, img.width - k})
            for (int y = cy; y < cy + k; ++y)
                for (int x = cx; x < cx + k; ++x, ++n) bg += img.texel(x, y);
    bg /= float(std::max(n, 1));
    PhotoSilhouette s;
    s.first.assign(size_t(img.height), -1.0);
    s.last.assign(size_t(img.height), -1.0);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const Vec3f d = img.texel(x, y) - bg;
            if (std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}) <= threshold) continue;
            if (s.first[size_t(y)] < 0) s.first[size_t(y)] = x;
            s.last[size_t(y)] = x;
        }
    return s;
}

PhotoSilhouette photo_silhouette(const FacePhoto& photo) {
    return photo_silhouette(load_image(photo.image, photo.color_space));
}

}  // namespace kao
