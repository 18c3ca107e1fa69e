// Reference figures: the skin diced fine, the reference's points traced onto it both ways along
// their normals, the face region's distances summed up.
#include "render/reference_figures.h"
#include "face/face_layout.h"
#include "render/surface_distance.h"
#include "scene/camera_path.h"
#include "tessellate/dice.h"
#include <algorithm>
#include <cmath>

namespace kao {

ReferenceFigures reference_figures(const std::vector<Vec3f>& positions, const std::vector<Vec3f>& normals,
                                   const std::vector<uint32_t>& indices, const SplineSurface& fine,
                                   const PatchNetwork& skin, double face_width) {
    // A fine, view-independent tessellation: a camera far away on the axis that sees the face
    // 2000 pixels wide, 2 pixel edges (a thousandth of the face width).
    DicingCamera cam;
    cam.world_to_camera = look_at_matrix(Vec3d(0, 0, 50 * face_width), Vec3d(0, 0, 0), 0).inverse();
    cam.focal_px = 50 * 2000;
    cam.width = cam.height = 2000;
    const RayDevice device;
    const RayScene scene(device, dice(skin, cam, DicingRate{2.0, 1.0, 256}), std::vector<uint32_t>(skin.size(), 0));
    const std::vector<PointDistance> d = distances_along_normals(scene, positions, normals, float(0.25 * face_width));
    // Only the reference's outer skin counts: a scan's inner sheets (behind closed lids, a mouth
    // bag) are no surface a face build has.
    const std::vector<char> outer = outer_vertices(device, positions, normals, indices);
    const FaceLayout& layout = face_layout();
    const double w0 = layout.node.at("tr").y, w1 = layout.node.at("me").y;
    const auto& bu = fine.u().breaks();
    const auto& bw = fine.w().breaks();
    std::vector<double> inside;
    for (size_t k = 0; k < d.size(); ++k) {
        const PointDistance& p = d[k];
        if (p.distance < 0 || !outer[k]) continue;
        const int ku = int(p.patch) % fine.u().spans(), kw = int(p.patch) / fine.u().spans();
        const double u = 0.5 * (bu[size_t(ku)] + bu[size_t(ku + 1)]), w = 0.5 * (bw[size_t(kw)] + bw[size_t(kw + 1)]);
        if (std::abs(u - 0.5) <= 70.0 / 360.0 && w >= w0 && w <= w1) inside.push_back(p.distance / face_width);
    }
    ReferenceFigures f;
    f.points = inside.size();
    if (inside.empty()) return f;
    for (double x : inside) f.mean += x;
    f.mean /= double(inside.size());
    std::sort(inside.begin(), inside.end());
    f.p95 = inside[std::min(inside.size() - 1, size_t(0.95 * double(inside.size())))];
    return f;
}

}  // namespace kao
