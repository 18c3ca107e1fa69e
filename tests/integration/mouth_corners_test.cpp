// The mouth's corners on photographed faces [S3.2, S4.3 extended]: the fitted head puts the demo
// face's corners about 0.6 cm behind the photographed points, and each test head's by a similar
// amount. The build passes through them, and the skin about each corner keeps the fitted head's
// own shape there: no fold pinched into the corner (seen as a dark slit in three-quarter views).
#include "face/face_head.h"
#include "face/face_layout.h"
#include "face/head_net.h"
#include "face/neutral_input.h"
#include "io/face_file.h"
#include "io/head_model_file.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>

namespace kao {
namespace {

namespace fs = std::filesystem;

using Surface = std::function<Vec3d(double, double)>;

Vec3d normal_of(const Surface& s, double u, double w) {
    const double h = 1e-5;
    return (s(u + h, w) - s(u - h, w)).cross(s(u, w + h) - s(u, w - h)).normalized();
}

// The largest angle (degrees) between the built skin's normal and the fitted head's own net's
// (every landmark where the head has it) over a window about a mouth corner's node, 0.02 in u and
// 0.03 in w each way: the cheek beyond the corner and both lips inside it, but for the lips' seam
// itself, where they tuck in toward each other.
double largest_turn_from_the_head(const FaceSurface& f, const SplineSurface& head, const std::string& corner) {
    const Vec2d c = face_layout().node.at(corner);
    const double out = c.x > 0.5 ? 1.0 : -1.0, step = 0.002;  // toward the cheek
    double worst = 0;
    for (int a = -10; a <= 10; ++a)
        for (int b = -15; b <= 15; ++b) {
            const double u = c.x + out * a * step, w = c.y + b * step;
            const bool inside = a < 0;
            if (inside && std::abs(w - c.y) < 0.007) continue;
            const bool lower = inside && w > c.y;
            const Vec3d n = normal_of([&](double x, double y) { return f.evaluate_photographed(x, y, lower); }, u, w);
            const Vec3d m = normal_of([&](double x, double y) { return head.evaluate(x, y); }, u, w);
            worst = std::max(worst, std::acos(std::clamp(n.dot(m), -1.0, 1.0)) * 180 / kPi);
        }
    return worst;
}

// While the head's net was pulled onto the photographed corners, 7 of these 8 corners turned 47
// to 101 degrees from the head (the eighth 44); with the corners left to the smoothing levels
// every one stays within 43.
TEST(MouthCorners, PhotographedCornersKeepTheFittedHeadsShapeAboutThem) {
    for (const char* face : {"scenes/faces/lee/face.json", "scenes/faces/test-heads/broad/face.json",
                             "scenes/faces/test-heads/long/face.json", "scenes/faces/test-heads/round/face.json"}) {
        const FaceDescription d = load_face_file((fs::path(KAO_SOURCE_DIR) / face).string());
        const PhotoReconstruction rec = reconstruct_points(d.photos, d.path);
        FittedHead fit;
        const FaceSurface f = build_face_surface(neutral_input(d, rec, face_head(d, rec, &fit)));
        for (const FeatureFit& p : f.fits) EXPECT_LE(p.residual, 1e-9) << face << ", " << p.name;
        const SplineSurface head = fitted_head_net(*shared_head_model(), fit, {});
        for (const std::string corner : {"ch_l", "ch_r"}) EXPECT_LT(largest_turn_from_the_head(f, head, corner), 45.0) << face << ", " << corner;
    }
}

}  // namespace
}  // namespace kao
