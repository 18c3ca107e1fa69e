// Reference heat maps: the reference traced by the heat shader, the skin rendered as in the zebra.
#include "inspection/reference_heat.h"
#include "io/gltf_mesh.h"
#include "inspection/image_drawing.h"
#include "inspection/inspection_views.h"
#include "io/png_output.h"
#include "render/frame_renderer.h"
#include "render/reference_head.h"
#include "shaders/distance_heat.h"
#include <cmath>
#include <filesystem>

namespace kao {

namespace {

// The colour scale along the bottom: -full scale at the left, +full scale at the right.
void draw_legend(Image& img) {
    const int h = 18, y0 = img.height - h - 6, x0 = 40, x1 = img.width - 40;
    for (int x = x0; x <= x1; ++x) {
        const float f = kHeatFullScale * (2.0f * float(x - x0) / float(x1 - x0) - 1.0f);
        for (int y = y0; y < y0 + h; ++y) {
            const Vec3f c = heat_colour(f);
            float* p = &img.rgb[3 * (size_t(y) * size_t(img.width) + size_t(x))];
            p[0] = c.x, p[1] = c.y, p[2] = c.z;
        }
    }
    const int ticks = int(std::lround(kHeatFullScale / 0.02f));  // every 0.02 of the face width
    for (int k = -ticks; k <= ticks; ++k) {
        const double x = std::floor(x0 + (x1 - x0) * (0.5 + 0.5 * double(k) / ticks)) + 0.5;  // a pixel's centre
        draw_line(img, Vec2d(x, y0 - (k == 0 ? 9 : 5)), Vec2d(x, y0 + 5), 1.2, Vec3f(0.0f));
    }
}

void render_heat(const std::string& path, const FaceInstance& face, const FaceSurface& s, const RayScene& reference,
                 const Vec3d& dir) {
    Shot shot = view_shot(face, s, points_centre(s), dir, 1.6);
    shot.settings.samples = 1;  // two rays into the reference per sample; the colours are smooth
    FacePatches p = s.patches();
    p.patches.resize(s.skin_patch_count());
    shot.surfaces = {Surface{"skin", std::move(p.patches), face.transform, {}}};
    const DistanceHeatShader heat(reference, float(s.face_width));
    const FrameRenderer renderer(shot, {&heat}, {});
    Image img = film_image(renderer.render(1).film);
    draw_legend(img);
    write_png(path, img);
}

}  // namespace

void write_reference_heat(const std::string& dir, const FaceInstance& face, const FaceSurface& s,
                          const std::string& reference_mesh) {
    namespace fs = std::filesystem;
    fs::create_directories(dir);
    const RayDevice device;
    const TexturedMesh mesh = load_gltf_mesh(reference_mesh);
    const RayScene reference(device, traced_triangles(mesh.positions, mesh.normals, mesh.indices), {0});
    const double side = face.reconstruction().mapping.side_sign;
    render_heat((fs::path(dir) / "reference_heat_front.png").string(), face, s, reference, Vec3d(0, 0, 1));
    render_heat((fs::path(dir) / "reference_heat_side.png").string(), face, s, reference,
                Vec3d(side > 0 ? -1 : 1, 0, 0.0001));
}

}  // namespace kao
