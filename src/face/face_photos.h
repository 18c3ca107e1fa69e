// FacePhotos: the feature points a user entered on the front and the side photograph [S4.1,
// S4.2], in pixels (origin at the top-left corner, x right, y down), with an optional calibration
// (world units per pixel and the pixel of the world origin) when the photos' scale is known.
#pragma once
#include "base/math.h"
#include <map>
#include <optional>
#include <string>

namespace kao {

struct PhotoCalibration {
    double units_per_pixel = 1;
    Vec2d origin_px{0, 0};  // the pixel where the world origin projects
};

struct FacePhoto {
    std::string image;        // path, resolved against the face file's folder
    std::string color_space;  // e.g. "sRGB"
    int width = 0, height = 0;  // pixels (0 if the image was not read)
    std::optional<PhotoCalibration> calibration;
    std::map<std::string, Vec2d> points;  // landmark name -> pixel
};

// Which side of the subject the side photo shows. Right: the camera is on the subject's right and
// the face looks toward the image's right edge; left: toward the left edge.
enum class ShownSide { Right, Left };

struct FacePhotos {
    FacePhoto front;  // image right is the subject's left (+X), image up is +Y
    FacePhoto side;   // image right is +Z (shows right) or -Z (shows left), image up is +Y
    ShownSide shows = ShownSide::Right;
};

}  // namespace kao
