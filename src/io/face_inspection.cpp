// Face inspection: overlays drawn into the photos; renders through the normal frame pipeline.
#include "io/face_inspection.h"
#include "io/image_input.h"
#include "io/png_output.h"
#include "io/shader_binding.h"
#include "render/frame_renderer.h"
#include <cmath>
#include <filesystem>

namespace kao {

namespace {

void dot(Image& img, const Vec2d& c, double r, const Vec3f& col) {
    for (int y = int(c.y - r); y <= int(c.y + r); ++y)
        for (int x = int(c.x - r); x <= int(c.x + r); ++x) {
            if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
            if ((Vec2d(x + 0.5, y + 0.5) - c).length() > r) continue;
            float* p = &img.rgb[3 * (size_t(y) * size_t(img.width) + size_t(x))];
            p[0] = col.x;
            p[1] = col.y;
            p[2] = col.z;
        }
}

void line(Image& img, const Vec2d& a, const Vec2d& b, const Vec3f& col) {
    const int n = std::max(1, int((b - a).length()));
    for (int k = 0; k <= n; ++k) dot(img, a + (b - a) * (double(k) / n), 0.6, col);
}

// The patch borders of the part of the surface that faces the photo's camera, and the points.
void overlay(Image& img, const FaceSurface& s, const FaceInstance& face, bool front) {
    const PhotoMapping& m = face.reconstruction.mapping;
    auto px = [&](const Vec3d& p) { return front ? m.front_pixel(p) : m.side_pixel(p); };
    const Vec3d view = front ? Vec3d(0, 0, 1) : Vec3d(m.side_sign < 0 ? 1 : -1, 0, 0);
    const auto& bu = s.fine.u().breaks();
    const auto& bw = s.fine.w().breaks();
    const Vec3f border(0.1f, 0.6f, 1.0f), point(1.0f, 0.15f, 0.1f);
    for (int pass = 0; pass < 2; ++pass) {
        const auto& along = pass == 0 ? bu : bw;
        const auto& across = pass == 0 ? bw : bu;
        for (double c : across)
            for (size_t k = 0; k + 1 < along.size(); ++k)
                for (int t = 0; t < 4; ++t) {
                    const double a0 = along[k] + (along[k + 1] - along[k]) * t / 4.0, a1 = along[k] + (along[k + 1] - along[k]) * (t + 1) / 4.0;
                    const Vec3d p0 = pass == 0 ? s.fine.evaluate(a0, c) : s.fine.evaluate(c, a0);
                    const Vec3d p1 = pass == 0 ? s.fine.evaluate(a1, c) : s.fine.evaluate(c, a1);
                    const double u = pass == 0 ? a0 : c;
                    const double facing = std::cos(2 * kPi * (u - 0.5)) * view.z + std::sin(2 * kPi * (u - 0.5)) * view.x;
                    if (facing > 0.05) line(img, px(p0), px(p1), border);
                }
    }
    const auto& points = front ? face.description.photos.front.points : face.description.photos.side.points;
    for (const auto& [name, p] : points) dot(img, p, 3.0, point);
}

void render_view(const std::string& path, const FaceInstance& face, const FaceSurface& s, const Vec3d& dir) {
    Shot shot;
    shot.path = face.description.path;
    shot.format = Format{640, 640, 1.0};
    shot.faces = {face};
    shot.settings.samples = 4;
    Vec3d centre(0.0);
    for (const FeatureFit& f : s.fits) centre += f.on_surface / double(s.fits.size());
    const double size = (s.fit("v")->on_surface - s.fit("me")->on_surface).length() * 1.6;
    CameraKey key;
    key.position = centre + dir.normalized() * (size * 4.0);
    key.look_at = centre;
    key.focal_mm = 36.0 * 4.0;  // the head's height and a half fills the frame
    shot.camera = CameraPath({key}, CameraPath::Aim::LookAt, 36, 36);
    shot.light.direction = dir.normalized() + Vec3d(0.2, 0.5, 0.0);
    const BoundShaders shaders = bind_shaders(shot);
    const FrameRenderer renderer(shot, shaders.per_surface());
    write_png(path, renderer.render(1).film, Vec3f(0.18f, 0.18f, 0.18f));
}

}  // namespace

void write_face_inspection(const std::string& dir, const FaceInstance& face, const FaceSurface& s) {
    namespace fs = std::filesystem;
    fs::create_directories(dir);
    const FacePhotos& ph = face.description.photos;
    for (bool front : {true, false}) {
        const FacePhoto& photo = front ? ph.front : ph.side;
        Image img = load_image(photo.image, photo.color_space);
        overlay(img, s, face, front);
        write_png((fs::path(dir) / (front ? "front_points.png" : "side_points.png")).string(), img);
    }
    const double side = face.reconstruction.mapping.side_sign;
    render_view((fs::path(dir) / "model_front.png").string(), face, s, Vec3d(0, 0, 1));
    render_view((fs::path(dir) / "model_side.png").string(), face, s, Vec3d(side > 0 ? -1 : 1, 0, 0.0001));
    render_view((fs::path(dir) / "model_three_quarter.png").string(), face, s, Vec3d(0.7, 0.25, 0.7));
    render_view((fs::path(dir) / "model_top.png").string(), face, s, Vec3d(0, 1, 0.05));
}

}  // namespace kao
