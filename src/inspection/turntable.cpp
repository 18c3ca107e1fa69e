// Turntable: four renders through the frame pipeline, side by side.
#include "inspection/turntable.h"
#include "inspection/inspection_views.h"
#include "io/png_output.h"
#include <algorithm>
#include <cmath>

namespace kao {

namespace {

Image render_turn(const FaceInstance& face, const FaceSurface& s, double degrees, DecodedPhotos& photos) {
    const double a = radians(degrees);
    const Shot view = view_shot(face, s, points_centre(s), Vec3d(std::sin(a), 0.0, std::cos(a)), 1.6);
    return render_face_view(view, face, s, SkinShading::Lit, photos);  // as a shot renders it
}

}  // namespace

void write_turntable(const std::string& path, const FaceInstance& face, const FaceSurface& s, DecodedPhotos& photos) {
    Image strip;
    for (int k = 0; k < 4; ++k) {
        const Image view = render_turn(face, s, kTurntableDegrees[k], photos);
        if (strip.rgb.empty()) strip = Image{view.width * 4, view.height, std::vector<float>(view.rgb.size() * 4)};
        const int x0 = k * view.width;
        for (int y = 0; y < view.height; ++y)
            std::copy_n(&view.rgb[3 * size_t(y) * size_t(view.width)], 3 * size_t(view.width),
                        &strip.rgb[3 * (size_t(y) * size_t(strip.width) + size_t(x0))]);
    }
    write_png(path, strip);
}

}  // namespace kao
