// Shot evaluation: surfaces into the world, the camera at a frame time.
#include "scene/shot.h"
#include "face/face_surface.h"

namespace kao {

WorldSurfaces build_world_surfaces(const Shot& shot) {
    std::vector<BiquarticPatch> patches;
    std::vector<WorldSphere> spheres;
    auto owner = std::make_shared<std::vector<uint32_t>>();
    for (size_t s = 0; s < shot.surfaces.size(); ++s) {
        for (const BiquarticPatch& p : shot.surfaces[s].patches) {
            patches.push_back(p.transformed(shot.surfaces[s].transform));
            owner->push_back(uint32_t(s));
        }
    }
    for (size_t f = 0; f < shot.faces.size(); ++f) {
        const FaceInstance& face = shot.faces[f];
        const FaceSurface built = build_face_surface(FaceBuildInput(face.reconstruction.points));
        for (const BiquarticPatch& p : built.fine.patches()) {
            patches.push_back(p.transformed(face.transform));
            owner->push_back(uint32_t(shot.surfaces.size() + f));
        }
        for (int k = 0; k < 2; ++k) {
            const Eyeball& e = built.eyes[k];
            const double scale = transform_direction(face.transform, Vec3d(1, 0, 0)).length();
            spheres.push_back({transform_point(face.transform, e.center), e.radius * scale,
                               transform_direction(face.transform, e.forward).normalized(),
                               uint32_t(shot.surfaces.size() + shot.faces.size() + 2 * f + size_t(k))});
        }
    }
    return {std::make_shared<PatchNetwork>(std::move(patches)), owner, spheres};
}

FrameState evaluate(const Shot& shot, const WorldSurfaces& world, double frame) {
    FrameState fs;
    fs.frame = frame;
    fs.network = world.network;
    fs.patch_surface = world.patch_surface;
    fs.spheres = world.spheres;
    fs.camera = shot.camera.at(frame);
    return fs;
}

}  // namespace kao
